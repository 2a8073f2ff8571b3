// Decoding a message from the bus without trusting it. The generated C++ decoders return < 0 for a wrong type
// hash or short data, but throw for a negative or huge array count (std::vector::resize of the count: a
// std::length_error or std::bad_alloc), which would unwind through LCM's C dispatch and end the process. One
// corrupted byte on the bus must cost one undecodable message, nothing more (issue 17, fault injection).
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>

namespace sepnav {

// gnss_measurements_t's fingerprint before gnss_obs_t gained its signal field (2026-12-17, docs/icd.md "Old logs"):
// a message carrying it is a log of the older contract, which readers name instead of counting it undecodable.
inline constexpr std::uint64_t kGnssMeasurementsFingerprintBeforeSignal = 0x32b48d5009403c5aULL;

inline bool is_measurements_before_signal(const void* data, std::size_t size) noexcept
{
    if (size < 8) return false;
    const unsigned char* b = static_cast<const unsigned char*>(data);
    std::uint64_t h = 0;
    for (int k = 0; k < 8; ++k) h = (h << 8) | b[k];
    return h == kGnssMeasurementsFingerprintBeforeSignal;
}

template <class MessageType>
bool decode_message(MessageType& out, const void* data, std::size_t size) noexcept
{
    try {
        return out.decode(data, 0, static_cast<int>(size)) >= 0;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace sepnav
