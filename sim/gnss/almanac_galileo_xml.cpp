#include "gnss/almanac_galileo_xml.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "environment/constants.hpp"
#include "gnss/input_error.hpp"
#include "gnss/system_time.hpp"
#include "gnss/text_fields.hpp"

namespace sepnav {

namespace {

constexpr size_t kMaxFileBytes = 16u << 20;  // an almanac is a few tens of kB

// The text with every <!-- comment --> blanked (newlines kept, so offsets and line numbers stay).
std::string blank_comments(const std::string& text, const std::string& name, const std::vector<size_t>& line_starts)
{
    std::string out = text;
    size_t pos = 0;
    while ((pos = out.find("<!--", pos)) != std::string::npos) {
        const size_t end = out.find("-->", pos + 4);
        if (end == std::string::npos) {
            const int line = static_cast<int>(std::upper_bound(line_starts.begin(), line_starts.end(), pos) -
                                              line_starts.begin());
            throw GnssInputError(name + ":" + std::to_string(line) + ": an XML comment opened here is not closed");
        }
        for (size_t k = pos; k < end + 3; ++k)
            if (out[k] != '\n') out[k] = ' ';
        pos = end + 3;
    }
    return out;
}

class Scanner {
public:
    Scanner(const std::string& text, const std::string& name) : name_(name)
    {
        line_starts_.push_back(0);
        for (size_t k = 0; k < text.size(); ++k)
            if (text[k] == '\n') line_starts_.push_back(k + 1);
        text_ = blank_comments(text, name, line_starts_);
    }

    int line_of(size_t pos) const
    {
        return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), pos) -
                                line_starts_.begin());
    }

    // Offset of the next opening tag <tag> or <tag attr...> in [from, to), npos if none; *content the offset
    // just after its '>'. A self-closing <tag/> is found with *self_closing set.
    size_t open(const std::string& tag, size_t from, size_t to, size_t* content, bool* self_closing = nullptr) const
    {
        const std::string key = "<" + tag;
        size_t pos = from;
        while ((pos = text_.find(key, pos)) != std::string::npos && pos < to) {
            const size_t after = pos + key.size();
            const char c = after < text_.size() ? text_[after] : '\0';
            if (c == '>' || c == '/' || std::isspace(static_cast<unsigned char>(c))) {
                const size_t gt = text_.find('>', after);
                if (gt == std::string::npos || gt >= to)
                    throw GnssInputError(name_ + ":" + std::to_string(line_of(pos)) + ": element <" + tag +
                                         "> is not closed by '>'");
                if (self_closing) *self_closing = text_[gt - 1] == '/';
                *content = gt + 1;
                return pos;
            }
            pos = after;
        }
        return std::string::npos;
    }

    // Offset of </tag> at or after from, before to (npos if none).
    size_t close(const std::string& tag, size_t from, size_t to) const
    {
        const size_t pos = text_.find("</" + tag + ">", from);
        return pos < to ? pos : std::string::npos;
    }

    // The trimmed text of the first <tag>...</tag> in [from, to); found = false when there is none.
    struct Value {
        bool found = false;
        std::string text;
        int line = 0;
    };
    Value value(const std::string& tag, size_t from, size_t to) const
    {
        Value v;
        size_t content = 0;
        bool self_closing = false;
        const size_t pos = open(tag, from, to, &content, &self_closing);
        if (pos == std::string::npos) return v;
        v.found = true;
        v.line = line_of(pos);
        if (self_closing) return v;
        const size_t end = close(tag, content, to);
        if (end == std::string::npos)
            throw GnssInputError(name_ + ":" + std::to_string(v.line) + ": element <" + tag + "> has no </" + tag +
                                 ">");
        v.text = trim(text_.substr(content, end - content));
        return v;
    }

    const std::string& text() const { return text_; }

private:
    std::string name_;
    std::string text_;
    std::vector<size_t> line_starts_;
};

}  // namespace

std::vector<GalileoAlmanacEntry> parse_galileo_almanac_xml(const std::string& text, const std::string& name)
{
    const Scanner sc(text, name);
    std::vector<GalileoAlmanacEntry> out;
    size_t pos = 0;
    const size_t n = sc.text().size();
    for (;;) {
        size_t content = 0;
        const size_t start = sc.open("svAlmanac", pos, n, &content);
        if (start == std::string::npos) break;
        const int line = sc.line_of(start);
        const size_t end = sc.close("svAlmanac", content, n);
        if (end == std::string::npos)
            throw GnssInputError(name + ":" + std::to_string(line) + ": element <svAlmanac> has no </svAlmanac>");
        auto need = [&](const char* tag) {
            const Scanner::Value v = sc.value(tag, content, end);
            if (!v.found)
                throw make_parse_error(name, line, tag, "", "element missing from the <svAlmanac> starting here");
            return v;
        };
        auto num = [&](const char* tag, double lo, double hi) {
            const Scanner::Value v = need(tag);
            return parse_double_in(v.text, name, v.line, tag, lo, hi);
        };
        auto integer = [&](const char* tag, long lo, long hi) {
            const Scanner::Value v = need(tag);
            return static_cast<int>(parse_int_in(v.text, name, v.line, tag, lo, hi));
        };
        GalileoAlmanacEntry a;
        a.source_line = line;
        // Ranges: the ICD's field widths and scale factors (Table 67), so every value a satellite can broadcast.
        a.svid = integer("SVID", 1, 36);
        a.delta_sqrt_a = num("aSqRoot", -8.0, 8.0);
        a.e = num("ecc", 0.0, 0.032);
        a.delta_i_sc = num("deltai", -0.0625, 0.0625);
        a.omega0_sc = num("omega0", -1.0, 1.0);
        a.omega_dot_sc_s = num("omegaDot", -1.2e-7, 1.2e-7);
        a.argp_sc = num("w", -1.0, 1.0);
        a.m0_sc = num("m0", -1.0, 1.0);
        a.af0_s = num("af0", -0.0625, 0.0625);
        a.af1 = num("af1", -1.5e-8, 1.5e-8);
        a.iod = integer("iod", 0, 15);
        a.t0a_s = num("t0a", 0.0, 604799.0);
        a.wna = integer("wna", 0, 3);
        const Scanner::Value hs = sc.value("statusE1B", content, end);
        if (hs.found) a.health_e1b = static_cast<int>(parse_int_in(hs.text, name, hs.line, "statusE1B", 0, 3));
        for (const GalileoAlmanacEntry& b : out)
            if (b.svid == a.svid)
                throw make_parse_error(name, line, "SVID", std::to_string(a.svid),
                                       "SVID appears twice (first at line " + std::to_string(b.source_line) + ")");
        out.push_back(a);
        pos = end;
    }
    if (out.empty()) throw GnssInputError(name + ": no <svAlmanac> element: not a Galileo XML almanac");
    return out;
}

Constellation galileo_almanac_to_constellation(const std::vector<GalileoAlmanacEntry>& entries, const GpsTime& near,
                                               const std::string& name)
{
    using namespace constants;
    const SystemTime near_gst = to_system_time(GnssSystem::Galileo, near);
    Constellation c;
    c.system = GnssSystem::Galileo;
    c.source = name;
    for (const GalileoAlmanacEntry& a : entries) {
        // The full GST week congruent to wna modulo 4 whose t0a lies nearest `near`.
        int week = near_gst.week - ((near_gst.week - a.wna) % 4 + 4) % 4;
        double best = 1e300;
        int best_week = week;
        for (int w = week - 4; w <= week + 4; w += 4) {
            if (w < 0) continue;
            const double d = std::fabs((w - near_gst.week) * kSecondsPerWeek + (a.t0a_s - near_gst.sow_s));
            if (d < best) {
                best = d;
                best_week = w;
            }
        }
        SatelliteRecord s;
        s.system = GnssSystem::Galileo;
        s.id = a.svid;
        s.health = a.health_e1b;
        s.orbit_type = kOrbitMeo;
        KeplerOrbit& o = s.orbit;
        o.t_ref = from_system_time(GnssSystem::Galileo, best_week, a.t0a_s);
        o.sqrt_a = kGalileoAlmanacSqrtARef + a.delta_sqrt_a;
        o.e = a.e;
        o.i_ref = kGalileoAlmanacInclinationRefDeg * kDegToRad + a.delta_i_sc * kPi;
        // Omega_k = Omega_0 + (Omega_dot - omega_e) t_k - omega_e t0a (the GPS almanac form, t0a in GST seconds).
        o.node_lon_ref = a.omega0_sc * kPi - kGalEarthRate * a.t0a_s;
        o.node_dot = a.omega_dot_sc_s * kPi;
        o.argp = a.argp_sc * kPi;
        o.m_ref = a.m0_sc * kPi;
        o.delta_n = 0.0;
        o.gm = kGalGm;
        o.earth_rate = kGalEarthRate;
        s.clock_af0_s = a.af0_s;
        s.clock_af1 = a.af1;
        c.sats.push_back(s);
    }
    if (c.sats.empty()) throw GnssInputError(name + ": the almanac holds no satellites");
    return c;
}

Constellation load_galileo_almanac_xml(const std::string& path, const GpsTime& near)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GnssInputError(path + ": cannot open the Galileo almanac");
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0 || static_cast<size_t>(size) > kMaxFileBytes)
        throw GnssInputError(path + ": " + std::to_string(static_cast<long long>(size)) +
                             " bytes: larger than a Galileo almanac can be (16 MiB)");
    in.seekg(0);
    std::ostringstream ss;
    ss << in.rdbuf();
    return galileo_almanac_to_constellation(parse_galileo_almanac_xml(ss.str(), path), near, path);
}

}  // namespace sepnav
