#include "ttethernet/core/frame_codec.h"

#include <algorithm>
#include <array>
#include <cstring>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace tte {
namespace {

// CRC-32 (reflected, polynomial 0xedb88320) "slice by 8": table k holds the CRC of a byte
// followed by k zero bytes, so eight bytes are folded in with eight look-ups and no
// byte-serial dependency. Full-size pcap records compute one FCS per frame.
using crc_tables = std::array<std::array<std::uint32_t, 256>, 8>;
constexpr crc_tables make_crc_tables() {
    crc_tables t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
        t[0][i] = c;
    }
    for (std::size_t k = 1; k < 8; ++k)
        for (std::size_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xff];
    return t;
}
constexpr crc_tables crc_table = make_crc_tables();

// The CRC register is a polynomial over GF(2), bit 31 the coefficient of x^0 (reflected).
// Feeding it a zero byte multiplies it by x^8 modulo the CRC polynomial, so z zero bytes
// multiply it by x^(8 z): one product with a power looked up here (x^(8 z) for z up to a
// whole frame) instead of z table steps. Full-size best-effort frames are mostly zeros
// beyond their headers and payload.
using zero_powers = std::array<std::uint32_t, max_frame_bytes + 1>;
constexpr zero_powers make_zero_powers() {
    zero_powers t{};
    t[0] = 0x80000000u;   // x^0
    for (std::size_t z = 1; z < t.size(); ++z) t[z] = crc_table[0][t[z - 1] & 0xff] ^ (t[z - 1] >> 8);
    return t;
}
constexpr zero_powers zero_power = make_zero_powers();

// a * b modulo the CRC polynomial, both reflected: b times each term of a, b stepping
// through b, b x, b x^2, ... (branch-free: 32 rounds).
std::uint32_t multiply_mod_crc(std::uint32_t a, std::uint32_t b) {
    std::uint32_t product = 0;
    for (int i = 0; i < 32; ++i) {
        product ^= b & (0u - ((a >> (31 - i)) & 1u));
        b = (b >> 1) ^ (0xedb88320u & (0u - (b & 1u)));
    }
    return product;
}

// The register after `n` more bytes, slice by 8 (see crc_table).
std::uint32_t crc_feed_tables(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
    for (; n >= 8; n -= 8, p += 8) {
        c ^= std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
        c = crc_table[7][c & 0xff] ^ crc_table[6][(c >> 8) & 0xff] ^ crc_table[5][(c >> 16) & 0xff] ^
            crc_table[4][c >> 24] ^ crc_table[3][p[4]] ^ crc_table[2][p[5]] ^ crc_table[1][p[6]] ^ crc_table[0][p[7]];
    }
    for (; n > 0; --n, ++p) c = crc_table[0][(c ^ *p) & 0xff] ^ (c >> 8);
    return c;
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same by carry-less multiplication (PCLMULQDQ; Intel, "Fast CRC Computation for Generic
// Polynomials Using PCLMULQDQ", 2009, in its bit-reflected form): 16 bytes at a time are
// folded into a 128-bit remainder with two products, which is then reduced to 32 bits (a
// fold to 64 bits, one to 32, a Barrett reduction). With every port of a thousand end
// systems captured, the 8 KiB of tables were out of the cache at every record. The
// constants are x^k mod P for the fold distances (reflected, shifted one bit) and the
// Barrett pair (P and floor(x^64 / P), reflected). The first n mod 16 bytes go through the
// tables, so that the rest is whole blocks.
constexpr std::uint64_t fold_128_low = 0x1751997d0;    // x^(128+32) mod P
constexpr std::uint64_t fold_128_high = 0x0ccaa009e;   // x^(128-32) mod P
constexpr std::uint64_t fold_32 = 0x163cd6124;          // x^64 mod P
constexpr std::uint64_t barrett_p = 0x1db710641;        // P
constexpr std::uint64_t barrett_u = 0x1f7011641;        // floor(x^64 / P)

__attribute__((target("pclmul"))) std::uint32_t crc_feed_clmul(std::uint32_t c, const std::uint8_t* p,
                                                                 std::size_t n) {
    const std::size_t head = n % 16;
    c = crc_feed_tables(c, p, head);
    p += head;
    n -= head;
    __m128i x = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), _mm_cvtsi32_si128(static_cast<int>(c)));
    const __m128i fold = _mm_set_epi64x(fold_128_high, fold_128_low);
    for (p += 16, n -= 16; n > 0; p += 16, n -= 16) {
        const __m128i low = _mm_clmulepi64_si128(x, fold, 0x00);
        const __m128i high = _mm_clmulepi64_si128(x, fold, 0x11);
        x = _mm_xor_si128(_mm_xor_si128(low, high), _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
    }
    // 128 -> 64 bits (this also appends the 32 zero bits the CRC's definition has).
    x = _mm_xor_si128(_mm_srli_si128(x, 8), _mm_clmulepi64_si128(fold, x, 0x01));
    // 64 -> 32 bits.
    const __m128i low32 = _mm_set_epi32(0, 0, 0, -1);
    x = _mm_xor_si128(_mm_srli_si128(x, 4),
                      _mm_clmulepi64_si128(_mm_and_si128(x, low32), _mm_set_epi64x(0, fold_32), 0x00));
    // Barrett: the remainder of the 64-bit value by P.
    const __m128i barrett = _mm_set_epi64x(barrett_u, barrett_p);
    __m128i t = _mm_clmulepi64_si128(_mm_and_si128(x, low32), barrett, 0x10);
    t = _mm_clmulepi64_si128(_mm_and_si128(t, low32), barrett, 0x00);
    x = _mm_xor_si128(x, t);
    return static_cast<std::uint32_t>(_mm_cvtsi128_si32(_mm_srli_si128(x, 4)));
}

// (__builtin_cpu_init: this may run before libgcc has looked at the processor.)
const bool has_clmul = (__builtin_cpu_init(), __builtin_cpu_supports("pclmul"));
#endif

std::uint32_t crc_feed(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
    if (n >= 16 && has_clmul) return crc_feed_clmul(c, p, n);
#endif
    return crc_feed_tables(c, p, n);
}

#if __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
constexpr bool big_endian_host = true;
#else
constexpr bool big_endian_host = false;
#endif
std::uint16_t to_big_endian(std::uint16_t v) { return big_endian_host ? v : __builtin_bswap16(v); }
std::uint32_t to_big_endian(std::uint32_t v) { return big_endian_host ? v : __builtin_bswap32(v); }
std::uint64_t to_big_endian(std::uint64_t v) { return big_endian_host ? v : __builtin_bswap64(v); }

// Big-endian stores as one byte swap and one (unaligned) store each: the byte loops were not
// merged by the compiler, and put64 alone was 58 instructions, a third of encoding a record.
template <class T>
void put_big_endian(std::uint8_t* p, T v) {
    v = to_big_endian(v);
    std::memcpy(p, &v, sizeof v);
}
void put16(std::uint8_t* p, std::uint16_t v) { put_big_endian(p, v); }
void put32(std::uint8_t* p, std::uint32_t v) { put_big_endian(p, v); }
void put64(std::uint8_t* p, std::uint64_t v) { put_big_endian(p, v); }
std::uint16_t get16(const std::uint8_t* p) { return std::uint16_t((p[0] << 8) | p[1]); }
std::uint32_t get32(const std::uint8_t* p) {
    std::uint32_t v = 0; for (int i = 0; i < 4; ++i) v = (v << 8) | p[i]; return v;
}
std::uint64_t get64(const std::uint8_t* p) {
    std::uint64_t v = 0; for (int i = 0; i < 8; ++i) v = (v << 8) | p[i]; return v;
}

} // namespace

std::uint32_t crc32_ieee(const std::uint8_t* data, std::size_t n) { return crc_feed(0xffffffffu, data, n) ^ 0xffffffffu; }
std::uint32_t crc32_ieee_by_tables(const std::uint8_t* data, std::size_t n) {
    return crc_feed_tables(0xffffffffu, data, n) ^ 0xffffffffu;
}

std::uint32_t crc32_ieee_zero_padded(const std::uint8_t* data, std::size_t content, std::size_t n) {
    // Below a few hundred zeros, eight bytes per table step are cheaper than the 32 rounds
    // of a product (a minimum-size frame's 20-odd zeros: three steps).
    constexpr std::size_t product_from = 256;
    if (n < content + product_from) return crc32_ieee(data, n);
    std::uint32_t c = crc_feed(0xffffffffu, data, content);
    for (std::size_t zeros = n - content; zeros > 0;) {
        const std::size_t z = std::min<std::size_t>(zeros, max_frame_bytes);
        c = multiply_mod_crc(zero_power[z], c);
        zeros -= z;
    }
    return c ^ 0xffffffffu;
}

std::size_t encode_frame(const frame& f, std::uint8_t* out) { return encode_frame_prefix(f, out, max_frame_bytes); }

std::size_t encode_frame_prefix(const frame& f, std::uint8_t* out, std::size_t limit) {
    const std::size_t n = f.size < min_frame_bytes ? min_frame_bytes : f.size;
    // Headers and payload header always fit in the 64-byte minimum; beyond that, write
    // (and zero) only what the caller keeps — all of it once the FCS is wanted.
    const std::size_t keep = limit > n - fcs_bytes ? n : std::max<std::size_t>(limit, min_frame_bytes);
    std::memset(out, 0, keep);
    std::memcpy(out, f.dst.bytes.data(), 6);
    std::memcpy(out + 6, f.src.bytes.data(), 6);
    put16(out + 12, f.ethertype);
    std::uint8_t* p = out + eth_header_bytes;
    std::size_t content = eth_header_bytes + pcf_body_bytes;   // bytes that may be non-zero
    if (f.cls == traffic_class::pcf) {
        put32(p + 0, f.pcf.integration_cycle);
        put32(p + 4, f.pcf.membership_new);
        p[12] = f.pcf.sync_priority;
        p[13] = f.pcf.sync_domain;
        p[14] = static_cast<std::uint8_t>(f.pcf.type & 0x0f);
        put64(p + 20, f.pcf.transparent_clock);
    } else {
        p[0] = 'T';
        p[1] = 'S';
        p[2] = 1;
        p[3] = static_cast<std::uint8_t>(f.cls);
        put16(p + 4, f.vl);
        put32(p + 6, f.seq);
        put64(p + 10, static_cast<std::uint64_t>(f.created));
        const std::size_t room = keep - eth_header_bytes - ttesim_header_bytes - (keep == n ? fcs_bytes : 0);
        const std::size_t payload = std::min({std::size_t{f.data_len}, f.data.size(), room});
        std::memcpy(p + ttesim_header_bytes, f.data.data(), payload);
        content = eth_header_bytes + ttesim_header_bytes + payload;
    }
    if (keep == n) {
        // Everything after `content` is the zero fill above.
        const std::uint32_t fcs = crc32_ieee_zero_padded(out, content, n - fcs_bytes);
        // The FCS goes out least significant byte first.
        for (int i = 0; i < 4; ++i) out[n - 4 + i] = std::uint8_t(fcs >> (8 * i));
    }
    return n;
}

std::optional<decoded_frame> decode_frame(const std::uint8_t* b, std::size_t n) {
    if (n < eth_header_bytes + fcs_bytes) return std::nullopt;
    decoded_frame d;
    std::memcpy(d.dst.bytes.data(), b, 6);
    std::memcpy(d.src.bytes.data(), b + 6, 6);
    d.ethertype = get16(b + 12);
    d.size = n;
    std::uint32_t fcs = 0;
    for (int i = 0; i < 4; ++i) fcs |= std::uint32_t(b[n - 4 + i]) << (8 * i);
    d.fcs_ok = fcs == crc32_ieee(b, n - fcs_bytes);
    const std::uint8_t* p = b + eth_header_bytes;
    const std::size_t body = n - eth_header_bytes - fcs_bytes;
    if (d.ethertype == ethertype_pcf) {
        d.cls = traffic_class::pcf;
        if (body >= pcf_body_bytes) {
            pcf_fields f;
            f.integration_cycle = get32(p);
            f.membership_new = get32(p + 4);
            f.sync_priority = p[12];
            f.sync_domain = p[13];
            f.type = p[14] & 0x0f;
            f.transparent_clock = get64(p + 20);
            d.pcf = f;
        }
    } else if (body >= ttesim_header_bytes && p[0] == 'T' && p[1] == 'S' && p[2] == 1 &&
               p[3] <= static_cast<std::uint8_t>(traffic_class::be)) {
        // TT, RC or BE only: a PCF has its own body and EtherType, never this header (a
        // "PCF" here would be a class without PCF fields on a frame that is not a PCF).
        d.has_ttesim_header = true;
        d.cls = static_cast<traffic_class>(p[3]);
        d.vl = get16(p + 4);
        d.seq = get32(p + 6);
        d.created = static_cast<ps_t>(get64(p + 10));
    }
    return d;
}

} // namespace tte
