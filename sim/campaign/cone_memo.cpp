#include "campaign/cone_memo.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

namespace sepnav {

namespace {

constexpr char kMagic[8] = {'S', 'E', 'P', 'N', 'A', 'V', 'C', 'M'};
constexpr std::uint32_t kFormat = 1;
constexpr std::uint32_t kRecordBytes = 16 + 4 * kOutcomes;
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 16 + 8;
constexpr const char* kSuffix = ".conememo";

std::uint64_t mix(std::uint64_t x)
{
    // The finaliser of MurmurHash3 (fmix64): every input bit reaches every output bit.
    x ^= x >> 33;
    x *= 0xff51afd7ed558ccdULL;
    x ^= x >> 33;
    x *= 0xc4ceb9fe1a85ec53ULL;
    x ^= x >> 33;
    return x;
}

std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }

std::string hex(const ConeMemoKey& k)
{
    char buf[33];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(k.hi),
                  static_cast<unsigned long long>(k.lo));
    return buf;
}

template <class T>
void put(std::string& out, const T& v)
{
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

template <class T>
T get(const std::string& in, std::size_t at)
{
    T v;
    std::memcpy(&v, in.data() + at, sizeof(T));
    return v;
}

std::uint64_t check_of(const std::string& bytes, std::size_t n)
{
    MemoHasher h;
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) h.word(get<std::uint64_t>(bytes, i));
    std::uint64_t tail = 0;
    std::memcpy(&tail, bytes.data() + i, n - i);
    return h.word(tail).word(n).digest()[0];
}

}  // namespace

MemoHasher& MemoHasher::word(std::uint64_t w)
{
    // Two lanes with different multipliers and rotations, each word's position folded in.
    a_ = rotl(a_ ^ mix(w + n_), 27) * 0x9e3779b97f4a7c15ULL + 0x52dce729ULL;
    b_ = rotl(b_ ^ mix(w ^ 0xd6e8feb86659fd93ULL), 31) * 0xc2b2ae3d27d4eb4fULL + 0x38495ab5ULL + n_;
    ++n_;
    return *this;
}

MemoHasher& MemoHasher::number(double x)
{
    std::uint64_t w;
    std::memcpy(&w, &x, sizeof w);
    return word(w);
}

MemoHasher& MemoHasher::text(const std::string& s)
{
    word(s.size());
    for (std::size_t i = 0; i < s.size(); i += 8) {
        std::uint64_t w = 0;
        std::memcpy(&w, s.data() + i, std::min<std::size_t>(8, s.size() - i));
        word(w);
    }
    return *this;
}

std::array<std::uint64_t, 2> MemoHasher::digest() const
{
    const std::uint64_t a = mix(a_ ^ mix(n_)), b = mix(b_ + a);
    return {a ^ rotl(b, 17), b};
}

ConeMemoKey cone_memo_key(const TrialDraw& d, ConeAxis axis)
{
    // Exactly the draw's fields ConeGeometry::build reads (cone_geometry.cpp).
    MemoHasher h;
    h.word(static_cast<std::uint64_t>(axis)).word(static_cast<std::uint64_t>(static_cast<std::int64_t>(d.t0.week)));
    h.number(d.t0.tow_s).number(d.theta0_rad).number(d.window_s);
    for (int i = 0; i < 3; ++i) h.number(d.init.state.r_eci_m[i]).number(d.init.state.v_eci_m_s[i]);
    if (axis == ConeAxis::Momentum) {
        const auto& q = d.init.state.q_ib.coeffs();
        for (int i = 0; i < 4; ++i) h.number(q[i]);
        for (int i = 0; i < 9; ++i) h.number(d.init.inertia(i / 3, i % 3));
        for (int i = 0; i < 3; ++i) h.number(d.init.state.omega_b[i]);
    }
    const auto g = h.digest();
    return {g[0], g[1]};
}

ConeMemo::ConeMemo(const std::filesystem::path& dir, const ConeMemoKey& fingerprint)
    : folder_(dir / hex(fingerprint)), fingerprint_(fingerprint)
{
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw std::runtime_error("cone memo: cannot create " + folder_.string() + ": " + ec.message());
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(folder_, ec))
        if (entry.path().extension() == kSuffix) files.push_back(entry.path());  // .tmp-* of a killed writer: not read
    if (ec) throw std::runtime_error("cone memo: cannot list " + folder_.string() + ": " + ec.message());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) read_file(f);
    loaded_ = values_.size();
}

void ConeMemo::read_file(const std::filesystem::path& file)
{
    const std::string name = "cone memo: " + file.string();
    const std::string remove = " (the memo is a cache: remove " + folder_.string() + " and run again)";
    // The header first, and the file's size against its record count, before the body is read: a file of any size
    // costs no more memory than the records it says it holds.
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(name + ": not a regular file" + remove);
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (ec) throw std::runtime_error(name + ": cannot read its size: " + ec.message());
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error(name + ": cannot read");
    std::string bytes(kHeaderBytes, '\0');
    if (size < kHeaderBytes + 8 || !in.read(&bytes[0], static_cast<std::streamsize>(kHeaderBytes)) ||
        std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw std::runtime_error(name + ": not a cone memo file (magic)" + remove);
    const auto format = get<std::uint32_t>(bytes, 8), record = get<std::uint32_t>(bytes, 12);
    if (format != kFormat || record != kRecordBytes)
        throw std::runtime_error(name + ": format " + std::to_string(format) + " with " + std::to_string(record) +
                                 "-byte records, this sepnav reads format " + std::to_string(kFormat) + " with " +
                                 std::to_string(kRecordBytes) + remove);
    const ConeMemoKey fp{get<std::uint64_t>(bytes, 16), get<std::uint64_t>(bytes, 24)};
    if (!(fp == fingerprint_))
        throw std::runtime_error(name + ": fingerprint " + hex(fp) + " in the folder of " + hex(fingerprint_) + remove);
    const auto count = get<std::uint64_t>(bytes, 32);
    if (count > (size - kHeaderBytes - 8) / kRecordBytes || size != kHeaderBytes + count * kRecordBytes + 8)
        throw std::runtime_error(name + ": its " + std::to_string(size) + " bytes are not the " +
                                 std::to_string(count) + " records its header gives (cut short or damaged)" + remove);
    bytes.resize(static_cast<std::size_t>(size));
    if (!in.read(&bytes[kHeaderBytes], static_cast<std::streamsize>(size - kHeaderBytes)))
        throw std::runtime_error(name + ": cannot read its " + std::to_string(size) + " bytes" + remove);
    const std::size_t body = bytes.size() - 8;
    if (check_of(bytes, body) != get<std::uint64_t>(bytes, body))
        throw std::runtime_error(name + ": check word does not match its contents (damaged)" + remove);
    for (std::uint64_t r = 0; r < count; ++r) {
        const std::size_t at = kHeaderBytes + r * kRecordBytes;
        const ConeMemoKey k{get<std::uint64_t>(bytes, at), get<std::uint64_t>(bytes, at + 8)};
        std::array<float, kOutcomes> v;
        std::memcpy(v.data(), bytes.data() + at + 16, sizeof v);
        const auto [it, fresh] = values_.emplace(k, v);
        if (!fresh && std::memcmp(it->second.data(), v.data(), sizeof v) != 0)
            throw std::runtime_error(name + ": record " + std::to_string(r) + " (key " + hex(k) +
                                     ") differs from another file's value for the same trial geometry (a sepnav "
                                     "rebuilt from uncommitted edits, with the same code version?)" + remove);
    }
}

bool ConeMemo::find(const ConeMemoKey& key, std::array<float, kOutcomes>& out) const
{
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = values_.find(key);
    if (it == values_.end()) return false;
    out = it->second;
    ++hits_;
    return true;
}

void ConeMemo::add(const ConeMemoKey& key, const std::array<float, kOutcomes>& values)
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (values_.emplace(key, values).second) added_.emplace_back(key, values);
}

std::size_t ConeMemo::hits() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return hits_;
}

std::size_t ConeMemo::added() const
{
    std::lock_guard<std::mutex> lock(mutex_);
    return added_.size();
}

std::size_t ConeMemo::flush(int writer)
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (added_.empty()) return 0;
    std::string bytes;
    bytes.reserve(kHeaderBytes + added_.size() * kRecordBytes + 8);
    bytes.append(kMagic, 8);
    put(bytes, kFormat);
    put(bytes, kRecordBytes);
    put(bytes, fingerprint_.hi);
    put(bytes, fingerprint_.lo);
    put(bytes, static_cast<std::uint64_t>(added_.size()));
    for (const auto& [k, v] : added_) {
        put(bytes, k.hi);
        put(bytes, k.lo);
        bytes.append(reinterpret_cast<const char*>(v.data()), sizeof v);
    }
    put(bytes, check_of(bytes, bytes.size()));
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
    const std::string stem = std::to_string(ns) + "-" + std::to_string(::getpid()) + "-" + std::to_string(writer);
    const std::filesystem::path tmp = folder_ / (".tmp-" + stem), dst = folder_ / (stem + kSuffix);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) throw std::runtime_error("cone memo: cannot write " + tmp.string());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, dst, ec);
    if (ec) throw std::runtime_error("cone memo: cannot rename " + tmp.string() + " to " + dst.string() + ": " + ec.message());
    const std::size_t n = added_.size();
    added_.clear();
    return n;
}

}  // namespace sepnav
