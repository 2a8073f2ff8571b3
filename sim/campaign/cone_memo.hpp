// The cone memo (issue 15.3): the cone estimator's six critical cosines of a trial, kept on disk under a key made of
// exactly what its geometry reads, so that campaigns which share trials' geometry compute it once. The study's
// cone variants share a lot: the velocity axis of the aerodynamic cases follows the orbit alone, so the seven
// separation errors of the grid and both static-stability cases see the same critical half-angles trial by trial
// (each trial's RAAN, argument of latitude and epoch come from its own stream, whatever the separation error);
// the sensitivity rows that change only the atmosphere, the alpha_max convention or the success test re-use the
// base's; rows that repeat a grid point's configuration re-use it outright.
//
// What a value depends on (cone_geometry.cpp, cone_needed_values.cpp, critical_search): per trial the separation
// epoch (GPS week and second), the Earth rotation angle there, the window, the separation state (ECI position and
// velocity) and, for the momentum axis, the attitude, inertia and body rate that give K; per campaign the
// satellites' orbits, the axis kind, the co-rotating air (velocity axis), the antenna limit, the Earth blockage and
// its grazing margin, the cone steps and the three modes' window lengths, and the code version. The per-campaign
// part names the memo's sub-folder (fingerprint); the per-trial part is hashed into a 128-bit key.
//
// Layout: DIR/<fingerprint, 32 hex>/<writer>.conememo, one file per campaign process that computed new values
// (written to a temporary name and renamed, so a reader never sees half a file). A file:
//     "SEPNAVCM" | u32 format (1) | u32 record bytes (40) | 16 B fingerprint | u64 records |
//     records: 16 B key | 6 x f32 critical cosines (limited hot/warm/cold, full hot/warm/cold) |
//     u64 check (the 128-bit hash's first half over everything before it),
// in the writing machine's byte order. A file that is not such a file (magic, format, size, fingerprint, check), or
// two files that give one key different values (a binary rebuilt from uncommitted edits: same version), stops the campaign
// with the file named: the memo is a cache, so the fix is to remove the folder.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "campaign/cone_estimator.hpp"

namespace sepnav {

// 128-bit hash of a sequence of 64-bit words (doubles by their bits): not cryptographic; the memo is a local cache
// whose keys come from the simulator itself, and 128 bits leave no practical chance of two trials colliding.
class MemoHasher {
public:
    MemoHasher& word(std::uint64_t w);
    MemoHasher& number(double x);
    MemoHasher& text(const std::string& s);
    std::array<std::uint64_t, 2> digest() const;

private:
    std::uint64_t a_ = 0x8a5cd789635d2dffULL, b_ = 0x121fd2155c472f96ULL, n_ = 0;
};

struct ConeMemoKey {
    std::uint64_t hi = 0, lo = 0;
    bool operator==(const ConeMemoKey& o) const { return hi == o.hi && lo == o.lo; }
};
struct ConeMemoKeyHash {
    std::size_t operator()(const ConeMemoKey& k) const { return static_cast<std::size_t>(k.hi ^ (k.lo * 0x9e3779b97f4a7c15ULL)); }
};

// The per-trial key: what the geometry reads from the draw (header).
ConeMemoKey cone_memo_key(const TrialDraw& draw, ConeAxis axis);

class ConeMemo {
public:
    // Opens DIR/<fingerprint>/ (created when missing) and reads every memo file there; throws std::runtime_error
    // naming the file and what is wrong. fingerprint: ConeEstimator::memo_fingerprint().
    ConeMemo(const std::filesystem::path& dir, const ConeMemoKey& fingerprint);

    // Thread-safe. find: the values kept for key (from the files read at opening, or added since).
    bool find(const ConeMemoKey& key, std::array<float, kOutcomes>& out) const;
    void add(const ConeMemoKey& key, const std::array<float, kOutcomes>& values);

    // Writes the values added since opening to a new file (nothing when none); returns how many were written.
    // writer: distinguishes concurrent writers (the MPI rank); the file name adds the process id and the time.
    std::size_t flush(int writer = 0);

    std::size_t loaded() const { return loaded_; }
    std::size_t hits() const;
    std::size_t added() const;
    const std::filesystem::path& folder() const { return folder_; }

private:
    void read_file(const std::filesystem::path& file);

    std::filesystem::path folder_;
    ConeMemoKey fingerprint_;
    std::unordered_map<ConeMemoKey, std::array<float, kOutcomes>, ConeMemoKeyHash> values_;
    std::size_t loaded_ = 0;
    mutable std::mutex mutex_;
    std::vector<std::pair<ConeMemoKey, std::array<float, kOutcomes>>> added_;
    mutable std::size_t hits_ = 0;
};

}  // namespace sepnav
