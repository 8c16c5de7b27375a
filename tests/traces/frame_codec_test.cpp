// frame_codec: the bytes pcap traces carry. Expected values are written out by hand from
// as6802.md §1-§2 and IEEE 802.3, not computed with the codec.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "tests/traces/trace_test_frames.h"
#include "ttethernet/core/frame_codec.h"

namespace tte {
namespace {

using test::test_ct_marker;

std::vector<std::uint8_t> encode(const frame& f) {
    std::vector<std::uint8_t> b(max_frame_bytes + 16, 0xee);   // 0xee: detects writes past the end
    b.resize(encode_frame(f, b.data()) + 16);
    return b;
}

std::uint32_t fcs_of(const std::vector<std::uint8_t>& b, std::size_t n) {
    // Least significant byte first on the wire.
    return std::uint32_t(b[n - 4]) | std::uint32_t(b[n - 3]) << 8 | std::uint32_t(b[n - 2]) << 16 |
           std::uint32_t(b[n - 1]) << 24;
}

TEST(crc32, check_value_of_123456789) {
    const char* s = "123456789";
    EXPECT_EQ(crc32_ieee(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);
}

TEST(crc32, empty_input) { EXPECT_EQ(crc32_ieee(nullptr, 0), 0u); }

// The bit-serial definition of the IEEE 802.3 CRC-32.
std::uint32_t bitwise_crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0xedb88320u : c >> 1;
    }
    return ~c;
}

// The CRC (eight bytes per table step below 16 bytes and for the first n mod 16, else by
// carry-less multiplication where the processor has it) against the bit-serial definition,
// for every length up to 200 and every alignment of the start.
TEST(crc32, equals_the_bitwise_definition_at_every_length_and_alignment) {
    std::vector<std::uint8_t> data(1600);
    std::uint32_t x = 12345;
    for (auto& b : data) b = static_cast<std::uint8_t>((x = x * 1103515245u + 12345u) >> 16);
    for (std::size_t start = 0; start < 16; ++start)
        for (std::size_t n = 0; n <= 200; ++n) {
            ASSERT_EQ(crc32_ieee(data.data() + start, n), bitwise_crc32(data.data() + start, n)) << start << " " << n;
            // The tables alone (a processor without carry-less multiplication) too.
            ASSERT_EQ(crc32_ieee_by_tables(data.data() + start, n), bitwise_crc32(data.data() + start, n))
                << start << " " << n;
        }
    EXPECT_EQ(crc32_ieee(data.data() + 3, 1514), bitwise_crc32(data.data() + 3, 1514));
    EXPECT_EQ(crc32_ieee_by_tables(data.data() + 3, 1514), bitwise_crc32(data.data() + 3, 1514));
}

// The CRC of a buffer that ends in zeros, a long run of them taken as one product by
// x^(8 z) (a frame's worth at a time), a short one by the table steps, against the
// bit-serial definition over the whole buffer: splits of content and zeros around the
// switch-over (256 zeros) and the frame size, and longer runs of zeros than a frame.
TEST(crc32, zero_padded_equals_the_crc_of_the_whole_buffer) {
    std::vector<std::uint8_t> data(4000);
    std::uint32_t x = 777;
    for (auto& b : data) b = static_cast<std::uint8_t>((x = x * 1103515245u + 12345u) >> 16);
    std::vector<std::uint8_t> buf(data.size());
    int checked = 0;
    for (const std::size_t n : {0, 1, 8, 64, 100, 255, 256, 257, 300, 511, 1514, 1518, 1519, 1600, 3036, 3100, 4000})
        for (const std::size_t content : {0, 1, 7, 42, 250, 254, 255, 256, 257, 1000, 1262, 1263, 1264, 2000, 4000}) {
            if (content > n + 1) continue;
            const std::size_t c = std::min(content, n);
            std::fill(buf.begin(), buf.end(), 0);
            std::copy(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(c), buf.begin());
            ASSERT_EQ(crc32_ieee_zero_padded(buf.data(), content, n), bitwise_crc32(buf.data(), n)) << n << " " << content;
            ++checked;
        }
    EXPECT_GT(checked, 150);
}

// A full-size best-effort frame (a short payload, then zeros): its FCS against the
// bit-serial CRC of the encoded bytes.
TEST(frame_codec, a_full_size_frame_carries_the_crc_of_all_its_bytes) {
    frame_pool pool;
    for (const std::uint8_t data_len : {0, 1, 30, 64}) {
        auto f = test::critical_frame(pool, traffic_class::rc, 0x101, max_frame_bytes);
        f->data_len = data_len;
        for (std::size_t i = 0; i < f->data.size(); ++i) f->data[i] = static_cast<std::uint8_t>(i * 7 + 3);
        const auto b = encode(*f);
        EXPECT_EQ(fcs_of(b, max_frame_bytes), bitwise_crc32(b.data(), max_frame_bytes - 4)) << int{data_len};
    }
}

TEST(frame_codec, fcs_is_crc_of_the_frame_lsb_first_with_the_802_3_residue) {
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 100);
    const auto b = encode(*f);
    EXPECT_EQ(fcs_of(b, 100), crc32_ieee(b.data(), 96));
    // A receiver running the CRC over frame + FCS gets the fixed 802.3 residue.
    EXPECT_EQ(crc32_ieee(b.data(), 100), 0x2144DF1Cu);
}

TEST(frame_codec, tt_frame_of_64_bytes_has_marker_ctid_and_length_field) {
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 0x1234, 64, 7);
    f->created = 0x0102030405060708;
    const auto b = encode(*f);
    ASSERT_EQ(b.size() - 16, 64u);
    const std::uint8_t expected_header[] = {
        0x03, 0x04, 0x05, 0x06, 0x12, 0x34,   // CT marker, CT-ID big-endian
        0x02, 0x00, 0x00, 0x00, 0x00, 0x01,   // source
        0x00, 0x2e,                           // 802.3 length: 46 payload bytes
        'T', 'S', 1, 0,                       // ttesim header: magic, version, class TT
        0x12, 0x34,                           // vl
        0x00, 0x00, 0x00, 0x07,               // seq
        0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x08};   // created
    EXPECT_EQ(std::memcmp(b.data(), expected_header, sizeof expected_header), 0);
    for (std::size_t i = sizeof expected_header; i < 60; ++i) EXPECT_EQ(b[i], 0) << "padding byte " << i;
    EXPECT_EQ(b[64], 0xee) << "wrote past the frame";
}

TEST(frame_codec, short_frames_are_padded_to_64_bytes) {
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::rc, 1, 64);
    f->size = 20;
    EXPECT_EQ(encode(*f).size() - 16, 64u);
}

TEST(frame_codec, application_data_is_cut_to_the_room_in_the_frame) {
    frame_pool pool;
    auto f = test::critical_frame(pool, traffic_class::tt, 1, 64);
    f->data_len = 64;
    for (std::size_t i = 0; i < 64; ++i) f->data[i] = std::uint8_t(0xa0 + i);
    const auto b = encode(*f);
    // 64 - 14 header - 18 ttesim header - 4 FCS = 28 bytes of data fit.
    for (std::size_t i = 0; i < 28; ++i) EXPECT_EQ(b[32 + i], std::uint8_t(0xa0 + i));
    EXPECT_EQ(crc32_ieee(b.data(), 64), 0x2144DF1Cu);
    EXPECT_EQ(b[64], 0xee);
}

TEST(frame_codec, pcf_layout_follows_as6802) {
    frame_pool pool;
    pcf_fields p;
    p.integration_cycle = 0x11223344;
    p.membership_new = 0x80000001;
    p.sync_priority = 0x04;
    p.sync_domain = 0x02;
    p.type = 0xf8;   // only the low nibble goes on the wire
    p.transparent_clock = 0x0102030405060708;
    auto f = test::pcf_frame(pool, 0x0042, p);
    const auto b = encode(*f);
    ASSERT_EQ(b.size() - 16, 64u);
    EXPECT_EQ(b[12], 0x89);
    EXPECT_EQ(b[13], 0x1d);
    const std::uint8_t body[] = {0x11, 0x22, 0x33, 0x44,   // 14: integration cycle
                                 0x80, 0x00, 0x00, 0x01,   // 18: membership
                                 0, 0, 0, 0,               // 22: reserved
                                 0x04, 0x02,               // 26: sync priority, sync domain
                                 0x08, 0, 0, 0, 0, 0,      // 28: type in the low nibble, reserved
                                 1, 2, 3, 4, 5, 6, 7, 8};  // 34: transparent clock
    EXPECT_EQ(std::memcmp(b.data() + 14, body, sizeof body), 0);
    EXPECT_EQ(b[28] & 0xf0, 0);
    for (std::size_t i = 42; i < 60; ++i) EXPECT_EQ(b[i], 0) << "padding byte " << i;
    EXPECT_EQ(crc32_ieee(b.data(), 64), 0x2144DF1Cu);
}

TEST(frame_codec, pcf_round_trip) {
    frame_pool pool;
    pcf_fields p;
    p.integration_cycle = 0xfffffffe;
    p.membership_new = 0x3f;
    p.sync_priority = 7;
    p.sync_domain = 9;
    p.type = 0x4;
    p.transparent_clock = 123456ULL << 16;
    auto f = test::pcf_frame(pool, 0x0011, p);
    const auto b = encode(*f);
    const auto d = decode_frame(b.data(), 64);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->fcs_ok);
    EXPECT_EQ(d->cls, traffic_class::pcf);
    EXPECT_EQ(d->dst, mac_address::critical(test_ct_marker, 0x0011));
    EXPECT_EQ(d->ethertype, ethertype_pcf);
    ASSERT_TRUE(d->pcf);
    EXPECT_EQ(d->pcf->integration_cycle, p.integration_cycle);
    EXPECT_EQ(d->pcf->membership_new, p.membership_new);
    EXPECT_EQ(d->pcf->sync_priority, p.sync_priority);
    EXPECT_EQ(d->pcf->sync_domain, p.sync_domain);
    EXPECT_EQ(d->pcf->type, p.type);
    EXPECT_EQ(d->pcf->transparent_clock, p.transparent_clock);
}

TEST(frame_codec, data_frames_round_trip) {
    frame_pool pool;
    for (traffic_class c : {traffic_class::tt, traffic_class::rc, traffic_class::be}) {
        for (std::uint16_t size : {64, 65, 300, 1518}) {
            auto f = c == traffic_class::be ? test::be_frame(pool, 9, size, 77)
                                            : test::critical_frame(pool, c, 0x0200, size, 77);
            f->created = 987654321012;
            f->data_len = 5;
            for (std::size_t i = 0; i < 5; ++i) f->data[i] = std::uint8_t(i + 1);
            const auto b = encode(*f);
            ASSERT_EQ(b.size() - 16, size);
            const auto d = decode_frame(b.data(), size);
            ASSERT_TRUE(d);
            EXPECT_TRUE(d->fcs_ok);
            EXPECT_TRUE(d->has_ttesim_header);
            EXPECT_EQ(d->cls, c);
            EXPECT_EQ(d->vl, f->vl);
            EXPECT_EQ(d->seq, 77u);
            EXPECT_EQ(d->created, 987654321012);
            EXPECT_EQ(d->size, size);
            EXPECT_EQ(d->dst, f->dst);
            EXPECT_EQ(d->src, f->src);
            EXPECT_EQ(d->ethertype, f->ethertype);
            EXPECT_EQ(b[32], 1);
            EXPECT_EQ(b[36], 5);
        }
    }
}

TEST(frame_codec, corrupted_frame_fails_the_fcs) {
    frame_pool pool;
    auto f = test::be_frame(pool, 1, 128);
    auto b = encode(*f);
    b[40] ^= 0x10;
    const auto d = decode_frame(b.data(), 128);
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->fcs_ok);
}

TEST(frame_codec, foreign_and_short_frames) {
    std::vector<std::uint8_t> b(64, 0);
    b[12] = 0x08;   // IPv4, no ttesim header
    const auto d = decode_frame(b.data(), b.size());
    ASSERT_TRUE(d);
    EXPECT_FALSE(d->has_ttesim_header);
    EXPECT_FALSE(d->pcf);
    EXPECT_FALSE(decode_frame(b.data(), 17));
}

} // namespace
} // namespace tte

namespace tte {
namespace {

TEST(frame_codec, prefix_encoding_equals_the_start_of_the_full_frame) {
    frame_pool pool;
    auto f = test::be_frame(pool, 7, 1518, 99);
    f->data_len = 40;
    for (std::uint8_t i = 0; i < 40; ++i) f->data[i] = static_cast<std::uint8_t>(0xa0 + i);
    std::vector<std::uint8_t> full(max_frame_bytes), part(max_frame_bytes, 0xee);
    ASSERT_EQ(encode_frame(*f, full.data()), 1518u);
    for (std::size_t limit : {64u, 70u, 128u, 1517u, 1518u}) {
        std::fill(part.begin(), part.end(), 0xee);
        EXPECT_EQ(encode_frame_prefix(*f, part.data(), limit), 1518u);
        const auto diff = std::mismatch(full.begin(), full.begin() + static_cast<long>(limit), part.begin());
        EXPECT_EQ(diff.first - full.begin(), static_cast<long>(limit)) << "limit " << limit;
        if (limit < 1514) {
            EXPECT_EQ(part[limit], 0xee) << "filled padding past the limit " << limit;
        }
    }
}

// same_wire_bytes compares exactly what goes on the wire: a change to any field the encoder
// writes makes the frames differ (and their bytes), a change to simulation metadata or to
// data beyond data_len does neither. (A capture reuses a frame's encoding when it holds: a
// field it missed would leave stale bytes in the trace.)
TEST(frame_codec, same_wire_bytes_is_exactly_equal_bytes_on_the_wire) {
    frame_pool pool;
    auto base = test::critical_frame(pool, traffic_class::rc, 0x1234, 300, 7);
    base->data_len = 20;
    for (std::uint8_t i = 0; i < 20; ++i) base->data[i] = static_cast<std::uint8_t>(0x40 + i);
    base->created = 123'456'789;
    // integration cycle, membership, sync priority, sync domain, type (IN), transparent clock
    const pcf_fields pf{5, 0x0f, 2, 3, 0x2, 0x1234'5678};
    auto pcf = test::pcf_frame(pool, 0x0a, pf);

    struct change {
        const char* what;
        bool on_wire;
        void (*apply)(frame&);
    };
    const change frame_changes[] = {
        {"ethertype", true, [](frame& f) { f.ethertype ^= 1; }},
        {"size", true, [](frame& f) { f.size += 1; }},
        {"dst", true, [](frame& f) { f.dst.bytes[5] ^= 1; }},
        {"src", true, [](frame& f) { f.src.bytes[0] ^= 0x10; }},
        {"class", true, [](frame& f) { f.cls = traffic_class::tt; }},
        {"vl", true, [](frame& f) { f.vl ^= 1; }},
        {"seq", true, [](frame& f) { f.seq += 1; }},
        {"created", true, [](frame& f) { f.created += 1; }},
        {"data_len", true, [](frame& f) { f.data_len -= 1; }},
        {"first data byte", true, [](frame& f) { f.data[0] ^= 1; }},
        {"last data byte", true, [](frame& f) { f.data[19] ^= 1; }},
        {"data beyond data_len", false, [](frame& f) { f.data[20] ^= 1; }},
        {"source_device", false, [](frame& f) { f.source_device += 1; }},
        {"fault", false, [](frame& f) { f.fault = 3; }},
        {"source_tx", false, [](frame& f) { f.source_tx += 1000; }},
        {"residence_start", false, [](frame& f) { f.residence_start += 1000; }},
        {"pcf fields", false, [](frame& f) { f.pcf.transparent_clock += 1; }},
    };
    const change pcf_changes[] = {
        {"integration_cycle", true, [](frame& f) { f.pcf.integration_cycle += 1; }},
        {"membership_new", true, [](frame& f) { f.pcf.membership_new ^= 0x100; }},
        {"sync_priority", true, [](frame& f) { f.pcf.sync_priority += 1; }},
        {"sync_domain", true, [](frame& f) { f.pcf.sync_domain += 1; }},
        {"type", true, [](frame& f) { f.pcf.type = 0x4; }},
        {"type's high bits (not encoded)", false, [](frame& f) { f.pcf.type |= 0x20; }},
        {"transparent_clock", true, [](frame& f) { f.pcf.transparent_clock += 1; }},
        {"dst", true, [](frame& f) { f.dst.bytes[2] ^= 1; }},
        {"vl", false, [](frame& f) { f.vl ^= 1; }},
        {"seq", false, [](frame& f) { f.seq += 1; }},
        {"created", false, [](frame& f) { f.created += 1; }},
        {"data", false, [](frame& f) { f.data[0] ^= 1; }},
        {"residence_start", false, [](frame& f) { f.residence_start += 1000; }},
    };
    const auto check = [&](const frame& original, const change& c) {
        frame changed;
        changed.assign_fields(original);
        EXPECT_TRUE(same_wire_bytes(original, changed)) << c.what << ": a copy";
        c.apply(changed);
        EXPECT_EQ(same_wire_bytes(original, changed), !c.on_wire) << c.what;
        EXPECT_EQ(same_wire_bytes(changed, original), !c.on_wire) << c.what;
        EXPECT_EQ(encode(original) == encode(changed), !c.on_wire) << c.what;
    };
    for (const change& c : frame_changes) check(*base, c);
    for (const change& c : pcf_changes) check(*pcf, c);
}

} // namespace
} // namespace tte
