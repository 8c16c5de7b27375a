#pragma once
// The one frame type for all traffic (design.md "Frames").
//
// A frame holds the fields that go on the wire (addresses, EtherType/length, size, the
// ttesim payload header, PCF fields, a little application data) plus simulation
// metadata that never goes on the wire. Bytes are produced only on demand by
// frame_codec (pcap). Frames live in a frame_pool and travel as frame_ref handles, so the
// frame path does no heap allocation once the pool is warm; a multicast frame is one
// object shared by all its copies.
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "ttethernet/core/mac.h"
#include "ttethernet/core/time.h"

namespace tte {

enum class traffic_class : std::uint8_t { tt = 0, rc = 1, be = 2, pcf = 3 };
constexpr int traffic_class_count = 4;
const char* to_string(traffic_class c);

// AS6802 PCF body fields (as6802.md §2.1); used from the synchronisation issue on.
struct pcf_fields {
    std::uint32_t integration_cycle = 0;
    std::uint32_t membership_new = 0;
    std::uint8_t sync_priority = 0;
    std::uint8_t sync_domain = 0;
    std::uint8_t type = 0;                  // 0x2 IN, 0x4 CS, 0x8 CA
    std::uint64_t transparent_clock = 0;    // units of 2^-16 ns
};

class frame_pool;

// The fields every hop reads (the pool's reference count among them) share the first cache
// line, the frame starting one: in a large network each line of a frame a hop visits is a
// cache miss (the count was in the last of three lines, the size in the first). The
// application data and the PCF fields follow.
struct alignas(64) frame {
  private:
    friend class frame_pool;
    friend class frame_ref;
    frame_pool* owner_ = nullptr;
    std::uint32_t refs_ = 0;

  public:
    // On the wire, but for the fields marked "metadata" (simulation only).
    // TT/RC frames carry an 802.3 length (payload bytes, <= 1500) as DTU does; PCFs 0x891d;
    // BE frames an EtherType (default 0x88b5, IEEE local experimental).
    std::uint16_t ethertype = 0;
    std::uint16_t size = min_frame_bytes;   // bytes incl. FCS, 64..1518
    mac_address dst;
    mac_address src;
    std::uint16_t vl = 0;                   // CT-ID (TT/RC/PCF) or BE flow number
    traffic_class cls = traffic_class::be;
    std::uint8_t data_len = 0;              // application data after the ttesim header
    std::uint32_t seq = 0;                  // per VL / flow, from 0
    std::uint16_t source_device = 0;        // metadata
    std::uint8_t fault = 0;                 // metadata: a scripted fault made this frame (babbling): its number + 1
    ps_t created = 0;                       // when the sender's application produced it
    ps_t source_tx = -1;                    // metadata: first bit leaving the source end system
    ps_t residence_start = 0;               // metadata: PCF: local time it entered the device holding it

    // On the wire, read for few frames.
    std::array<std::uint8_t, 64> data{};
    pcf_fields pcf;

    // Copies every field but the pool bookkeeping (a relayed PCF is a new frame).
    void assign_fields(const frame& o) {
        frame_pool* owner = owner_;
        const std::uint32_t refs = refs_;
        *this = o;
        owner_ = owner;
        refs_ = refs;
    }
};

// Bytes of the ttesim payload header (frame_codec): magic "TS", version, class, vl, seq, created.
constexpr std::uint32_t ttesim_header_bytes = 18;

// Recycles frames; never shrinks. Not thread-safe (the SystemC kernel is single-threaded).
class frame_pool {
  public:
    frame_pool() = default;
    frame_pool(const frame_pool&) = delete;
    frame_pool& operator=(const frame_pool&) = delete;
    ~frame_pool();

    class frame_ref acquire();
    std::size_t live() const { return live_; }
    std::size_t capacity() const { return capacity_; }

  private:
    friend class frame_ref;
    void release(frame* f);
    std::vector<std::unique_ptr<frame[]>> chunks_;
    std::vector<frame*> free_;
    std::size_t live_ = 0;
    std::size_t capacity_ = 0;
};

// Intrusive, non-atomic reference to a pooled frame.
class frame_ref {
  public:
    frame_ref() = default;
    explicit frame_ref(frame* f) : f_(f) { if (f_) ++f_->refs_; }
    frame_ref(const frame_ref& o) : f_(o.f_) { if (f_) ++f_->refs_; }
    frame_ref(frame_ref&& o) noexcept : f_(std::exchange(o.f_, nullptr)) {}
    frame_ref& operator=(frame_ref o) noexcept { std::swap(f_, o.f_); return *this; }
    ~frame_ref() { reset(); }

    void reset() {
        if (f_ && --f_->refs_ == 0) f_->owner_->release(f_);
        f_ = nullptr;
    }
    frame* get() const { return f_; }
    frame* operator->() const { return f_; }
    frame& operator*() const { return *f_; }
    explicit operator bool() const { return f_ != nullptr; }

  private:
    frame* f_ = nullptr;
};

} // namespace tte
