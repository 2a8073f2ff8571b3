/* UBX messages used by the SepNav target, encoders and decoders with the field scale factors of the public u-blox
 * protocol description (u-blox 8 / u-blox M8 Receiver Description incl. Protocol Specification, UBX-13003221,
 * R25: chapter 32 "UBX protocol": UBX-RXM-RAWX, UBX-MGA-GPS-EPH, UBX-MGA-GLO-EPH, UBX-MGA-GLO-TIMEOFFSET,
 * UBX-MGA-INI-TIME_GNSS, UBX-NAV-PVT; the Galileo and BeiDou assistance UBX-MGA-GAL-EPH, -GAL-TIMEOFFSET and
 * -BDS-EPH as the u-blox ZED-F9P Interface Description, UBX-18010854 R04, 5.12.2.1, 5.12.4.1 and 5.12.4.3,
 * lays them out), and one project-private message, SEPNAV-FIX, for the SepNav quantities
 * that no u-blox message carries (fix status, problem, feasibility flags, satellites used, GDOP, residual RMS).
 *
 * Decoders check the payload length and type/version bytes and never read outside [payload, payload + len).
 * The geodesy and GPS-time helpers they use (and NMEA's UTC) are the core's public ones, fsw/fsw_util.h.
 * Encoders round each value to its field's scale (round half away from zero) and refuse values outside the
 * field's range; the quantization is documented per message in docs/hil.md and tested in tests/hil. */
#ifndef FSW_UBX_MSG_H
#define FSW_UBX_MSG_H

#include <stddef.h>
#include <stdint.h>

#include "fsw/fsw_nav.h"
#include "fsw_target/fsw_ubx.h"

#ifdef __cplusplus
extern "C" {
#endif

#define FSW_UBX_CLS_NAV 0x01u
#define FSW_UBX_ID_NAV_PVT 0x07u
#define FSW_UBX_ID_NAV_SAT 0x35u
#define FSW_UBX_CLS_RXM 0x02u
#define FSW_UBX_ID_RXM_RAWX 0x15u
#define FSW_UBX_CLS_CFG 0x06u
#define FSW_UBX_ID_CFG_RST 0x04u
#define FSW_UBX_CLS_MGA 0x13u
#define FSW_UBX_ID_MGA_GPS 0x00u /* type 0x01: EPH */
#define FSW_UBX_ID_MGA_GLO 0x06u /* type 0x01: EPH, 0x03: TIMEOFFSET */
#define FSW_UBX_ID_MGA_GAL 0x02u /* type 0x01: EPH, 0x03: TIMEOFFSET (0x02 is GAL-ALM) */
#define FSW_UBX_ID_MGA_BDS 0x03u /* type 0x01: EPH */
#define FSW_UBX_ID_MGA_INI 0x40u /* type 0x11: TIME_GNSS */
/* Project-private class (unused by u-blox); see docs/hil.md. */
#define FSW_UBX_CLS_SEPNAV 0xE0u
#define FSW_UBX_ID_SEPNAV_FIX 0x01u

#define FSW_UBX_RAWX_HEADER 16u
#define FSW_UBX_RAWX_BLOCK 32u
#define FSW_UBX_MGA_GPS_EPH_LEN 68u
#define FSW_UBX_MGA_GLO_EPH_LEN 48u
#define FSW_UBX_MGA_GLO_TIMEOFFSET_LEN 20u
#define FSW_UBX_MGA_INI_TIME_LEN 24u
#define FSW_UBX_MGA_GAL_EPH_LEN 76u
#define FSW_UBX_MGA_GAL_TIMEOFFSET_LEN 12u
#define FSW_UBX_MGA_BDS_EPH_LEN 88u
#define FSW_UBX_NAV_PVT_LEN 92u
#define FSW_UBX_NAV_SAT_HEADER 8u
#define FSW_UBX_NAV_SAT_BLOCK 12u
#define FSW_UBX_NAV_SAT_MAX FSW_MAX_CHANNELS /* satellites the encoder/decoder struct holds */
#define FSW_UBX_SEPNAV_FIX_HEADER 40u
#define FSW_UBX_SEPNAV_FIX_MAX_LEN (FSW_UBX_SEPNAV_FIX_HEADER + 2u * FSW_MAX_FIX_SATS)

/* gnssId (UBX-13003221 appendix "GNSS identifiers"; UBX-18010854 appendix A "Satellite numbering": svId GPS 1-32,
 * Galileo 1-36, BeiDou 1-37 there, 1-63 in later F9 firmware and in the contract, GLONASS slot 1-32) */
#define FSW_UBX_GNSS_GPS 0u
#define FSW_UBX_GNSS_GALILEO 2u
#define FSW_UBX_GNSS_BEIDOU 3u
#define FSW_UBX_SIG_BDS_B1C 5u /* RXM-RAWX sigId of BeiDou B1C (UBX-18010854 appendix B; D1 0, D2 1) */
#define FSW_UBX_GNSS_GLONASS 6u
#define FSW_UBX_GAL_SV_MAX 36
#define FSW_UBX_BDS_SV_MAX 63

/* The gnssId of an fsw_system_t (GPS 0, GLONASS 6, Galileo 2, BeiDou 3), -1 for another. */
int fsw_ubx_gnss_id(int system);
/* The fsw_system_t of a gnssId, FSW_SYS_NONE for one the target does not use (SBAS, QZSS, IMES, ...). */
int fsw_ubx_system(unsigned gnss_id);

typedef enum fsw_ubx_status {
    FSW_UBX_OK = 0,
    FSW_UBX_E_NULL = -1,        /* required pointer NULL */
    FSW_UBX_E_LENGTH = -2,      /* payload length not the message's */
    FSW_UBX_E_TYPE = -3,        /* type or version byte not supported */
    FSW_UBX_E_RANGE = -4,       /* value outside the field's range (encode) or a decoded value out of range */
    FSW_UBX_E_NOT_FINITE = -5,  /* NaN or infinity to encode */
    FSW_UBX_E_SPACE = -6,       /* output buffer too small */
    FSW_UBX_E_GRID = -7,        /* a time not on its field's grid (toe/toc 16 s, GLONASS tb 15 min) */
    FSW_UBX_E_TIME = -8         /* reference time needed to resolve week/day not valid */
} fsw_ubx_status_t;

const char *fsw_ubx_status_str(fsw_ubx_status_t s);

/* Which known message a frame is (class, id and, for MGA, the type byte). */
typedef enum fsw_ubx_msg_kind {
    FSW_UBX_MSG_UNKNOWN = 0,
    FSW_UBX_MSG_RXM_RAWX,
    FSW_UBX_MSG_MGA_GPS_EPH,
    FSW_UBX_MSG_MGA_GLO_EPH,
    FSW_UBX_MSG_MGA_GLO_TIMEOFFSET,
    FSW_UBX_MSG_MGA_INI_TIME_GNSS,
    FSW_UBX_MSG_NAV_PVT,
    FSW_UBX_MSG_SEPNAV_FIX,
    FSW_UBX_MSG_CFG_RST,
    FSW_UBX_MSG_NAV_SAT,
    FSW_UBX_MSG_MGA_GAL_EPH,
    FSW_UBX_MSG_MGA_GAL_TIMEOFFSET,
    FSW_UBX_MSG_MGA_BDS_EPH
} fsw_ubx_msg_kind_t;

fsw_ubx_msg_kind_t fsw_ubx_classify(const fsw_ubx_frame_t *f);

/* ---- UBX-RXM-RAWX (0x02 0x15), version 0x01: 16 + 32 numMeas bytes. */
typedef struct fsw_ubx_rawx_info {
    int8_t leap_s;     /* GPS - UTC, s */
    uint8_t rec_stat;
    uint8_t num_meas;  /* blocks in the message */
    uint8_t skipped;   /* blocks not turned into observations: other GNSS or signal, pseudorange not valid, capacity */
} fsw_ubx_rawx_info_t;

/* Encodes one epoch: rcvTow, week exact (R8, U2); prMes R8 exact; doMes R4 (Hz, float rounding); cno U1 (dB-Hz,
 * rounded to 1 dB-Hz); trkStat prValid. gnssId / svId / sigId (UBX-18010854 appendix B "Signal identifiers"):
 * GPS 0 / PRN 1..32 / 0 L1 C/A; GLONASS 6 / slot 1..FSW_MAX_GLO_SATS / 0 L1OF with freqId = k + 7 from
 * glo_freq[slot] (may be NULL: 7); Galileo 2 / SVID 1..36 / 0 E1 C; BeiDou 3 / PRN 1..63 / 0 B1I D1, or 1 B1I D2
 * for the GEO PRNs 1-5 and 59-63 (the satellites that broadcast D2), or 5 B1C (FSW_SIG_B1C). Other systems, or a
 * signal a system lacks: FSW_UBX_E_RANGE. */
fsw_ubx_status_t fsw_ubx_rawx_encode(const fsw_epoch_t *e, const int8_t *glo_freq /* [FSW_MAX_GLO_SATS + 1] */,
                                     int8_t leap_s, uint8_t *out, size_t cap, size_t *n);
/* Decodes into e the blocks with prValid of GPS L1 C/A (sigId 0), GLONASS L1OF (0), Galileo E1 C or E1 B (0, 1) and
 * BeiDou B1I D1 or D2 (0, 1) or B1C (5, as FSW_SIG_B1C), as systems 1..4; the rest (other GNSS or signal) skipped and counted in info. svId,
 * pseudorange, Doppler and C/N0 are the core's to check (FSW_REJ_OBS_*: PRN range, NaN, bands). */
fsw_ubx_status_t fsw_ubx_rawx_decode(const uint8_t *pl, uint16_t len, fsw_epoch_t *e, fsw_ubx_rawx_info_t *info);

/* ---- UBX-MGA-GPS-EPH (0x13 0x00, type 0x01): 68 bytes, IS-GPS-200 scale factors (angles in semicircles,
 * converted with the IS-GPS-200 value of pi). The message has no week: the decoder puts toe nearest ref. IODE is
 * sent as IODC (its low 8 bits, IS-GPS-200 20.3.4.4). M0, OMEGA0 and omega are wrapped into [-pi, pi) (the same
 * angle; the fields are signed semicircles). ura_m goes by URA index (IS-GPS-200 20.3.3.3.1.3), decoded
 * to the index's nominal value; fit interval flag 0 -> 4 h (0), 1 -> 6 h. */
fsw_ubx_status_t fsw_ubx_mga_gps_eph_encode(const fsw_gps_ephemeris_t *eph, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_mga_gps_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref,
                                            fsw_gps_ephemeris_t *eph);

/* ---- UBX-MGA-GLO-EPH (0x13 0x06, type 0x01): 48 bytes, GLONASS ICD scale factors: position 2^-11 km,
 * velocity 2^-20 km/s, acceleration 2^-30 km/s^2, gamma 2^-40, tau 2^-30 s, tb in 15 min of the GLONASS day
 * (UTC(SU) + 3 h). tb_tow_s converts with GPS - UTC = leap_s; the decoder puts tb within 12 h of ref. tau_gps_s
 * is not in this message (UBX-MGA-GLO-TIMEOFFSET): the decoder copies the argument. */
fsw_ubx_status_t fsw_ubx_mga_glo_eph_encode(const fsw_glo_ephemeris_t *eph, int leap_s, uint8_t *out, size_t cap,
                                            size_t *n);
fsw_ubx_status_t fsw_ubx_mga_glo_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref, int leap_s,
                                            double tau_gps_s, fsw_glo_ephemeris_t *eph);

/* ---- UBX-MGA-GLO-TIMEOFFSET (0x13 0x06, type 0x03): 20 bytes; tauGps I4 2^-31 s (GPS - GLONASS). */
fsw_ubx_status_t fsw_ubx_mga_glo_timeoffset_encode(double tau_gps_s, uint16_t day_n, uint8_t *out, size_t cap,
                                                   size_t *n);
fsw_ubx_status_t fsw_ubx_mga_glo_timeoffset_decode(const uint8_t *pl, uint16_t len, double *tau_gps_s);

/* ---- UBX-MGA-GAL-EPH (0x13 0x02, type 0x01, version 0): 76 bytes, the I/NAV ephemeris and clock with the Galileo
 * OS SIS ICD scale factors (angles in semicircles with the ICD's pi, 3.1415926535898; toe / toc 60 s; af0 2^-34,
 * af1 2^-46, af2 2^-59; BGD(E1,E5b) 2^-32 s, the ICD's scale: UBX-18010854 gives the field no scale). Carried:
 * nav_type I/NAV (an F/NAV set is refused: it needs BGD(E1,E5a), which the message has no field for; tgd1_s decodes
 * as 0), iod = iodc = IODnav (0..1023), health bits 0-1 E1-B HS and bit 2 E1-B DVS (the E5b pair is sent equal
 * and, on decode, range-checked and ignored), accuracy_m as the SISA(E1,E5b) index (ICD 5.1.11: the smallest
 * index whose value holds it, decoded to that value; above 6 m or negative: 255, NAPA, decoded as -1 m; the spare
 * indexes 126..254 refused). The message has no week: the decoder puts toe in the GST week (GPS week - 1024) that
 * puts it nearest ref, the target's GPS time, as MGA-GPS-EPH does. */
fsw_ubx_status_t fsw_ubx_mga_gal_eph_encode(const fsw_kepler_ephemeris_t *eph, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_mga_gal_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref,
                                            fsw_kepler_ephemeris_t *eph);

/* ---- UBX-MGA-GAL-TIMEOFFSET (0x13 0x02, type 0x03): 12 bytes, GGTO (Galileo OS SIS ICD 5.1.8): A0G I2 2^-35 s,
 * A1G I2 2^-51 s/s, t0G U1 3600 s, WN0G U1 (6 bits of the GST week). The encoder moves t_ref to the nearest whole
 * hour of the GST week and a0 along the line with it (a0 + a1 (t0G - t_ref): the same offset at every instant).
 * The decoder takes the GST week with those 6 bits nearest ref's (within 32 weeks). System Galileo only. */
fsw_ubx_status_t fsw_ubx_mga_gal_timeoffset_encode(const fsw_time_offset_t *off, uint8_t *out, size_t cap,
                                                   size_t *n);
fsw_ubx_status_t fsw_ubx_mga_gal_timeoffset_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref,
                                                   fsw_time_offset_t *off);

/* ---- UBX-MGA-BDS-EPH (0x13 0x03, type 0x01, version 0): 88 bytes, the D1/D2 ephemeris and clock with the
 * BDS-SIS-ICD-B1I scale factors (angles in semicircles with the ICD's pi; toe / toc 2^3 s; a0 2^-33, a1 2^-50,
 * a2 2^-66; TGD1 0.1 ns; Cuc, Cus, Cic, Cis 2^-31 rad as the ICD has them, where UBX-18010854 labels them
 * semicircles). Carried: iod = AODE, iodc = AODC (0..31 each), health = SatH1 (0, 1), accuracy_m by URA index
 * (the GPS table, BDS-SIS-ICD-B1I 5.2.4.5). Not carried: TGD2 (decoded 0; a B1I user applies TGD1) and the nav
 * type, which follows the PRN (D2 for the GEO PRNs 1-5 and 59-63, D1 otherwise: the encoder refuses another pairing).
 * No week: the decoder puts toe in the BDT week (GPS week - 1356, BDT = GPST - 14 s) nearest ref. No UBX message
 * carries BDT - GPST (A0GPS, A1GPS): the core takes 0 for it. */
fsw_ubx_status_t fsw_ubx_mga_bds_eph_encode(const fsw_kepler_ephemeris_t *eph, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_mga_bds_eph_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t ref,
                                            fsw_kepler_ephemeris_t *eph);

/* ---- UBX-MGA-INI-TIME_GNSS (0x13 0x40, type 0x11): 24 bytes; GPS week, tow s + ns, accuracy. */
fsw_ubx_status_t fsw_ubx_mga_ini_time_encode(fsw_gps_time_t t, double acc_s, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_mga_ini_time_decode(const uint8_t *pl, uint16_t len, fsw_gps_time_t *t);

/* ---- UBX-CFG-RST (0x06 0x04): 4 bytes; navBbrMask 0xFFFF is a cold start (the target re-initialises the
 * navigation state: the host sends it at each trial start). */
#define FSW_UBX_CFG_RST_LEN 4u
fsw_ubx_status_t fsw_ubx_cfg_rst_encode(uint16_t nav_bbr_mask, uint8_t reset_mode, uint8_t *out, size_t cap,
                                        size_t *n);
fsw_ubx_status_t fsw_ubx_cfg_rst_decode(const uint8_t *pl, uint16_t len, uint16_t *nav_bbr_mask);

/* ---- UBX-NAV-PVT (0x01 0x07): 92 bytes, fields as on the wire. */
typedef struct fsw_ubx_nav_pvt {
    uint32_t itow_ms;
    uint16_t year;
    uint8_t month, day, hour, min, sec;
    uint8_t valid;     /* bit 0 validDate, 1 validTime, 2 fullyResolved */
    uint32_t t_acc_ns;
    int32_t nano_ns;
    uint8_t fix_type;  /* 0 none, 2 2D, 3 3D */
    uint8_t flags;     /* bit 0 gnssFixOK */
    uint8_t flags2;
    uint8_t num_sv;
    int32_t lon_e7, lat_e7; /* deg 1e-7 */
    int32_t height_mm, hmsl_mm;
    uint32_t h_acc_mm, v_acc_mm;
    int32_t vel_n_mm_s, vel_e_mm_s, vel_d_mm_s, gspeed_mm_s;
    int32_t head_mot_e5; /* deg 1e-5 */
    uint32_t s_acc_mm_s, head_acc_e5;
    uint16_t pdop_e2;    /* 0.01 */
} fsw_ubx_nav_pvt_t;

fsw_ubx_status_t fsw_ubx_nav_pvt_encode(const fsw_ubx_nav_pvt_t *m, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_nav_pvt_decode(const uint8_t *pl, uint16_t len, fsw_ubx_nav_pvt_t *m);
/* From a fix: WGS-84 geodetic position (1e-7 deg, mm), NED velocity (mm/s), UTC date and time from the epoch's
 * GPS time minus leap_s. No fix: fix_type 0 and zero position. */
fsw_ubx_status_t fsw_ubx_nav_pvt_from_output(const fsw_nav_output_t *out, fsw_gps_time_t t, int leap_s,
                                             fsw_ubx_nav_pvt_t *m);
/* Back to WGS-84 ECEF, m and m/s. */
void fsw_ubx_nav_pvt_to_ecef(const fsw_ubx_nav_pvt_t *m, double pos_m[3], double vel_m_s[3]);

/* ---- UBX-NAV-SAT (0x01 0x35), version 1: 8 + 12 numSvs bytes. One block per receiver channel in use. flags:
 * bits 0-2 qualityInd (0 idle, 1 searching, 3 unusable (lock lost), 4 code locked), bit 3 svUsed, bits 8-10
 * orbitSource (1: ephemeris, for the satellites of the fix group). elev/azim in whole degrees from the fix (0 when
 * there is none or the satellite is not in the fix group); prRes, 0.1 m, for the fix group after a fix: pseudorange
 * minus the solution's model |R3(we tau) s - x| + b (+ isb for GLONASS), clamped to +-3276.7 m; 0 otherwise. The
 * atmosphere is not in that model (off above 50 km, where the flight module leaves it out too). */
#define FSW_UBX_NAV_SAT_SV_USED (1u << 3)
#define FSW_UBX_NAV_SAT_ORBIT_EPH (1u << 8)
typedef struct fsw_ubx_nav_sat_sv {
    uint8_t gnss_id, sv_id, cno;
    int8_t elev_deg;
    int16_t azim_deg;
    int16_t pr_res_dm;
    uint32_t flags;
} fsw_ubx_nav_sat_sv_t;

typedef struct fsw_ubx_nav_sat {
    uint32_t itow_ms;
    uint8_t num_svs;
    uint8_t skipped; /* decode: blocks beyond FSW_UBX_NAV_SAT_MAX */
    fsw_ubx_nav_sat_sv_t sv[FSW_UBX_NAV_SAT_MAX];
} fsw_ubx_nav_sat_t;

fsw_ubx_status_t fsw_ubx_nav_sat_from_output(const fsw_nav_output_t *out, fsw_gps_time_t t, fsw_ubx_nav_sat_t *m);
fsw_ubx_status_t fsw_ubx_nav_sat_encode(const fsw_ubx_nav_sat_t *m, uint8_t *out, size_t cap, size_t *n);
/* The block of channel c of out; 0 (sv untouched) when the channel has no GPS, GLONASS, Galileo or BeiDou
 * satellite. gnssId by fsw_ubx_gnss_id, svId the PRN / slot / SVID. */
int fsw_ubx_nav_sat_sv_from_output(const fsw_nav_output_t *out, int c, fsw_ubx_nav_sat_sv_t *sv);
/* from_output + encode without the fsw_ubx_nav_sat_t in between (the onboard application's RAM): cap must hold
 * the frame for FSW_MAX_CHANNELS blocks. */
fsw_ubx_status_t fsw_ubx_nav_sat_encode_output(const fsw_nav_output_t *out, fsw_gps_time_t t, uint8_t *buf,
                                               size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_nav_sat_decode(const uint8_t *pl, uint16_t len, fsw_ubx_nav_sat_t *m);

/* ---- SEPNAV-FIX (0xE0 0x01, project-private): 40 + 2 numUsed bytes; see docs/hil.md for the layout. */
typedef struct fsw_ubx_sepnav_fix {
    uint32_t itow_ms;
    int16_t week;
    int8_t status;     /* fsw_status_t of the fix */
    uint8_t problem;   /* fsw_problem_t */
    uint8_t feasible;  /* bit m: limited_feasible[m]; bit 3 + m: full_feasible[m] */
    uint8_t iterations;
    uint8_t num_used;
    double tow_s;      /* the measurement epoch's rcvTow, as received in RAWX (echo) */
    double clock_bias_m;
    float gdop, pdop, residual_rms_m;
    uint8_t used_gnss[FSW_MAX_FIX_SATS]; /* gnssId */
    uint8_t used_sv[FSW_MAX_FIX_SATS];
} fsw_ubx_sepnav_fix_t;

fsw_ubx_status_t fsw_ubx_sepnav_fix_from_output(const fsw_nav_output_t *out, fsw_gps_time_t t,
                                                fsw_ubx_sepnav_fix_t *m);
fsw_ubx_status_t fsw_ubx_sepnav_fix_encode(const fsw_ubx_sepnav_fix_t *m, uint8_t *out, size_t cap, size_t *n);
fsw_ubx_status_t fsw_ubx_sepnav_fix_decode(const uint8_t *pl, uint16_t len, fsw_ubx_sepnav_fix_t *m);

#ifdef __cplusplus
}
#endif

#endif
