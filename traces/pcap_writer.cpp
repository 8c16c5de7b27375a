#include "traces/pcap_writer.h"

#include <pcap/pcap.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "ttethernet/core/frame_codec.h"

namespace tte::traces {

// The 16-byte record header of the pcap format (libpcap's pcap_sf_pkthdr: seconds,
// fraction — here nanoseconds —, captured length, original length; 32 bits each, in host
// byte order as libpcap writes it).
constexpr std::size_t record_header_bytes = 16;

namespace {

// A frame is captured at every port it crosses, twice per link in an all-ports capture (sent
// and received) and four times through a switch, and encoding it (the FCS of a whole frame
// most of all) was a large part of a record's cost. This remembers the encoding of recently
// captured frames, one slot per frame object (by address), and reuses it only when the
// frame's wire fields are those it was encoded from (same_wire_bytes: whatever changed in
// the frame meanwhile, a PCF's transparent clock, a pooled frame reused, shows) and the limit
// is the same. One cache for every capture of the process: the simulation runs on one thread.
class encoding_cache {
  public:
    // encode_frame_prefix(f, out, limit): the same bytes, the same result.
    std::size_t encode(const frame& f, std::uint8_t* out, std::size_t limit) {
        slot& s = slots_[(reinterpret_cast<std::uintptr_t>(&f) / alignof(frame)) % slots_.size()];
        if (s.valid && s.limit == limit && same_wire_bytes(s.fields, f)) {
            ++hits_;   // (counted, not judged: a hit is the common case where the cache pays)
            // Most records are short or snapped: one fixed-size copy (inlined, a few vector
            // moves) instead of a library call; out has room for a whole frame anyway.
            if (s.written <= short_copy)
                std::memcpy(out, s.bytes.data(), short_copy);
            else
                std::memcpy(out, s.bytes.data(), s.written);
            return s.length;
        }
        const std::size_t length = encode_frame_prefix(f, out, limit);
        count_miss();
        if (keep_every_ > 1 && misses_in_window_ % keep_every_ != 0) return length;   // not kept (see count_miss)
        s.length = length;
        // What a record keeps of it: the limit (a snap length), or the whole frame.
        s.written = std::min<std::size_t>(s.length, limit);
        std::memcpy(s.bytes.data(), out, s.written);
        s.fields.assign_fields(f);
        s.limit = limit;
        s.valid = true;
        return s.length;
    }

  private:
    // Keeping an encoding costs a copy of its bytes and of the frame's fields into the slot,
    // which pays only where a frame's records come close together (in star.yaml three in four
    // records hit). With a thousand captures a frame's next record comes thousands of records
    // later, after its slot was taken (2 % hits at 1024 end systems), and the copies were
    // cache misses of their own. So after at least `window` look-ups (judged at a miss) the
    // cache estimates what share would hit if it kept every encoding; below one in eight it
    // keeps only every 16th (enough to see the share rise again), else all. Which records hit
    // never changes their bytes.
    static constexpr std::uint32_t window = 4096, sparse_every = 16;
    void count_miss() {
        if (++misses_in_window_ + hits_ < window) return;
        const std::uint64_t estimated_hits = hits_ * keep_every_;
        keep_every_ = estimated_hits * 8 < misses_in_window_ + hits_ ? sparse_every : 1;
        misses_in_window_ = hits_ = 0;
    }
    static constexpr std::size_t short_copy = 128;
    struct slot {
        frame fields;
        std::size_t limit = 0;
        std::size_t length = 0;    // the frame's length, encode_frame_prefix's result
        std::size_t written = 0;   // bytes of it in `bytes`: min(length, limit)
        bool valid = false;
        std::array<std::uint8_t, max_frame_bytes> bytes{};
    };
    std::array<slot, 64> slots_{};
    std::uint64_t misses_in_window_ = 0, hits_ = 0;
    std::uint32_t keep_every_ = 1;
};

encoding_cache& shared_encoding_cache() {
    static encoding_cache cache;
    return cache;
}

void check_indices(const network_names& names, std::uint16_t device, std::optional<std::uint16_t> port) {
    if (device >= names.devices.size())
        throw std::invalid_argument("pcap capture: no device with index " + std::to_string(device));
    const auto& d = names.devices[device];
    if (port && *port >= d.ports.size())
        throw std::invalid_argument("pcap capture: device " + d.name + " has no port " + std::to_string(*port));
}

} // namespace

pcap_capture::pcap_capture(const std::string& path, const network_names& names, std::uint16_t device,
                           std::optional<std::uint16_t> port, ps_t reorder_horizon, std::uint32_t snaplen,
                           std::size_t buffer_bytes)
    : path_(path), device_(device), port_(port), horizon_(reorder_horizon), snaplen_(snaplen) {
    check_indices(names, device, port);
    if (reorder_horizon < 0) throw std::invalid_argument("pcap capture " + path + ": negative reorder horizon");
    pcap_ = pcap_open_dead_with_tstamp_precision(DLT_EN10MB, snaplen ? static_cast<int>(snaplen) : 65535,
                                                 PCAP_TSTAMP_PRECISION_NANO);
    if (!pcap_) throw std::runtime_error("pcap capture " + path + ": libpcap could not create a handle");
    // Zero-filled now, so that their pages are faulted in before the run, not during it.
    out_.resize(std::max(buffer_bytes, min_buffer_bytes));
    spare_.resize(out_.size());
    buffered_.reserve(64);
    // libpcap writes the file header through our FILE; the records then go from out_ to
    // the file descriptor (see drain()).
    std::FILE* file = std::fopen(path.c_str(), "wb");
    dumper_ = file ? pcap_dump_fopen(pcap_, file) : nullptr;
    if (!dumper_) {
        const std::string reason = file ? pcap_geterr(pcap_) : std::strerror(errno);
        if (file) std::fclose(file);
        pcap_close(pcap_);
        pcap_ = nullptr;
        throw std::runtime_error("pcap capture: cannot create " + path + ": " + path + ": " + reason);
    }
    errno = 0;
    if (pcap_dump_flush(dumper_) != 0) fail(std::string("writing the file header failed: ") + std::strerror(errno ? errno : EIO));
    background_writer::shared().acquire();
    writer_held_ = true;
}

std::size_t pcap_capture::buffer_bytes_for(std::size_t captures) {
    if (captures == 0) return max_buffer_bytes;
    return std::clamp(total_buffer_bytes / captures, min_buffer_bytes, max_buffer_bytes);
}

pcap_capture::~pcap_capture() {
    try {
        close();
    } catch (...) {
        // A destructor must not throw; callers who care call close() themselves.
    }
}

bool pcap_capture::captures(port_id at) const {
    return at.device == device_ && (!port_ || at.port == *port_);
}

// --- hooks ---------------------------------------------------------------------------

void pcap_capture::on_transmit(port_id at, const frame& f, ps_t first_bit, ps_t /*last_bit*/) {
    if (!is_open()) return;
    if (captures(at)) add_record(at, f, first_bit, true);
    // A transmission is reported as it starts, so the current time is its first bit.
    advance(first_bit);
}

void pcap_capture::on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) {
    if (!is_open()) return;
    if (captures(at)) {
        // The record is still pending: it cannot become final before `when - horizon`, and
        // an abort happens before the frame's last bit, i.e. within one wire time of
        // first_bit. It is among the last few (searched from the end).
        const auto match = std::find_if(buffered_.rbegin(), buffered_.rend(), [&](const queued& q) {
            return q.timestamp == first_bit && q.is_transmit && q.source == &f && q.port.device == at.device &&
                   q.port.port == at.port;
        });
        if (match != buffered_.rend()) {
            // Its bytes leave the buffer; the younger records move down over them.
            const auto i = static_cast<std::size_t>(buffered_.rend() - match) - 1;
            const std::size_t from = buffered_[i].offset, n = buffered_[i].bytes;
            std::memmove(out_.data() + from, out_.data() + from + n, out_used_ - from - n);
            out_used_ -= n;
            for (std::size_t e = i + 1; e < buffered_.size(); ++e) buffered_[e].offset -= static_cast<std::uint32_t>(n);
            buffered_.erase(buffered_.begin() + static_cast<std::ptrdiff_t>(i));
            ++aborted_;
        }
    }
    advance(when);
}

void pcap_capture::on_receive(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) {
    if (!is_open()) return;
    if (captures(at)) add_record(at, f, first_bit, false);
    advance(last_bit);
}

void pcap_capture::on_corrupt(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) {
    if (!is_open()) return;
    if (captures(at)) add_record(at, f, first_bit, false, true);
    advance(last_bit);
}

// Other hooks carry no frame for the capture but tell the time, so records leave sooner.
void pcap_capture::on_drop(port_id, const frame&, drop_reason, ps_t when) {
    if (is_open()) advance(when);
}
void pcap_capture::on_deliver(std::uint16_t, const frame&, ps_t when) {
    if (is_open()) advance(when);
}

// --- reorder buffer --------------------------------------------------------------------

void pcap_capture::add_record(port_id at, const frame& f, ps_t timestamp, bool is_transmit, bool corrupt) {
    if (f.size > max_frame_bytes)
        throw std::length_error("pcap capture " + path_ + ": frame of " + std::to_string(f.size) +
                                " bytes exceeds " + std::to_string(max_frame_bytes));
    if (timestamp < now_ - horizon_)
        throw std::logic_error("pcap capture " + path_ + ": record at " + std::to_string(timestamp) +
                               " ps is older than the latest hook's time (" + std::to_string(now_) +
                               " ps) minus the reorder horizon of " + std::to_string(horizon_) +
                               " ps: the horizon is shorter than a frame's wire time");
    // Room at the end for a whole frame (the encoder may write up to max_frame_bytes even
    // for a snapped record): give the final records to the file, or else (records pending
    // over most of the buffer, a very long horizon) grow it.
    constexpr std::size_t most = record_header_bytes + max_frame_bytes;
    if (out_used_ + most > out_.size()) {
        drain(false);
        if (out_used_ + most > out_.size()) out_.resize(2 * out_.size() + most);
    }
    // The record goes to the end of the buffer: its pcap header (what pcap_dump() writes;
    // nanosecond pcap: the fraction field carries nanoseconds, sub-nanosecond picoseconds are
    // truncated), then the captured bytes.
    std::uint8_t* const dst = out_.data() + out_used_;
    const auto length = static_cast<std::uint32_t>(
        shared_encoding_cache().encode(f, dst + record_header_bytes, snaplen_ ? snaplen_ : max_frame_bytes));
    const std::uint32_t caplen = snaplen_ && length > snaplen_ ? snaplen_ : length;
    if (corrupt && length == f.size)
        for (std::uint32_t i = length - fcs_bytes; i < caplen; ++i) dst[record_header_bytes + i] ^= 0xff;
    const ps_t ns = timestamp / ps_per_ns;
    const std::uint32_t header[4] = {static_cast<std::uint32_t>(static_cast<std::int32_t>(ns / 1000000000)),
                                     static_cast<std::uint32_t>(ns % 1000000000), caplen, length};
    std::memcpy(dst, header, record_header_bytes);
    const auto n = static_cast<std::uint32_t>(record_header_bytes + caplen);
    const auto offset = static_cast<std::uint32_t>(out_used_);
    out_used_ += n;
    // The lines the next record of this capture will write: with a thousand captures they are
    // out of the cache by then, and each first store to one waited for the line to be read
    // (most of what zeroing a record's bytes cost). Asked for now, the reads overlap the run.
    for (std::size_t ahead = 0; ahead < 3 * 64; ahead += 64) __builtin_prefetch(out_.data() + out_used_ + ahead, 1);
    // The index entry is written field by field where it stays: built aside and copied in,
    // its 16-byte loads waited for the narrower stores that had just written it (a store-
    // forwarding stall, a quarter of the record's time in perf).
    const auto fill = [&](queued& e, std::uint32_t at_offset) {
        e.timestamp = timestamp;
        e.source = &f;
        e.offset = at_offset;
        e.bytes = n;
        e.port = at;
        e.is_transmit = is_transmit;
    };
    // After every record with the same or an earlier timestamp: ties keep their arrival order.
    // A reception (reported up to one wire time late) moves in front of the few younger
    // records, whose bytes move up to make room; it never passes a final record (those are
    // older than any record allowed in, checked above).
    if (buffered_.empty() || buffered_.back().timestamp <= timestamp) {
        fill(buffered_.emplace_back(), offset);
        // The index keeps the pending records and at most a few dozen final ones: it is
        // touched at every record, and with a thousand captures an index of every buffered
        // record (a few hundred lines each) left the caches between two records.
        if (buffered_.size() >= index_batch) finalize(final_records());
        return;
    }
    std::size_t i = buffered_.size() - 1;
    while (i > 0 && buffered_[i - 1].timestamp > timestamp) --i;
    const std::uint32_t moved_to = buffered_[i].offset;
    // (std::rotate moves byte by byte: three block copies instead.)
    std::array<std::uint8_t, most> moved;
    std::memcpy(moved.data(), dst, n);
    std::memmove(out_.data() + moved_to + n, out_.data() + moved_to, out_used_ - n - moved_to);
    std::memcpy(out_.data() + moved_to, moved.data(), n);
    // The younger entries move up one place, then their offsets move: vector::emplace, or
    // the other order, loaded entries (or its temporary) right after narrower stores to them
    // (the same stall).
    buffered_.emplace_back();
    std::memmove(&buffered_[i + 1], &buffered_[i], (buffered_.size() - 1 - i) * sizeof(queued));
    for (std::size_t e = i + 1; e < buffered_.size(); ++e) buffered_[e].offset += n;
    fill(buffered_[i], moved_to);
}

std::size_t pcap_capture::final_records() const {
    const ps_t limit = now_ - horizon_;
    const auto first_pending = std::lower_bound(buffered_.begin(), buffered_.end(), limit,
                                                [](const queued& e, ps_t t) { return e.timestamp < t; });
    return static_cast<std::size_t>(first_pending - buffered_.begin());
}

void pcap_capture::finalize(std::size_t records) {
    // The first `records` entries of the index are final: their bytes join the final prefix
    // of out_ (the offsets are into out_, so the others stay).
    if (records == 0) return;
    final_bytes_ = records == buffered_.size() ? out_used_ : buffered_[records].offset;
    finalized_ += records;
    buffered_.erase(buffered_.begin(), buffered_.begin() + static_cast<std::ptrdiff_t>(records));
}

void pcap_capture::drain(bool all) {
    // The final records go to the file straight from out_ (an fwrite per record cost about
    // 150 instructions, a third of the record; one fwrite per buffer still copied every byte
    // into stdio's buffer first), on the writer's thread; the others move to the start of
    // the other buffer, which becomes out_. Nothing is written once a write has failed.
    finalize(all ? buffered_.size() : final_records());
    const std::size_t bytes = final_bytes_;
    if (bytes == 0) return;
    wait_for_writes();   // the other buffer: written by now, as a rule
    check_file_error("writing");   // a failed write ends the capture here (fail() releases the file)
    const std::size_t pending = out_used_ - bytes;
    if (spare_.size() < out_.size()) spare_.resize(out_.size());   // out_ grew (add_record)
    std::memcpy(spare_.data(), out_.data() + bytes, pending);
    // The file header went through stdio and was flushed; from then on stdio's buffer stays
    // empty, so writing to its descriptor keeps the file in order.
    background_writer::shared().submit(channel_, fileno(pcap_dump_file(dumper_)), out_.data(), bytes);
    out_.swap(spare_);
    out_used_ = pending;
    final_bytes_ = 0;
    for (queued& q : buffered_) q.offset -= static_cast<std::uint32_t>(bytes);
}

void pcap_capture::wait_for_writes() {
    if (writer_held_) write_errno_ = background_writer::shared().wait(channel_);
}

void pcap_capture::check_file_error(const char* doing) {
    if (write_errno_ != 0) fail(std::string(doing) + " failed: " + std::strerror(write_errno_));
}

void pcap_capture::flush() {
    if (!is_open()) return;
    drain(true);
    wait_for_writes();
    check_file_error("writing");
    errno = 0;
    if (pcap_dump_flush(dumper_) != 0) fail(std::string("flush failed: ") + std::strerror(errno ? errno : EIO));
}

void pcap_capture::close() {
    if (!is_open()) return;
    flush();   // on failure flush() has released the file already
    release_file();
}

void pcap_capture::release_file() {
    if (writer_held_) {
        wait_for_writes();   // nothing may write to the descriptor once it is closed
        background_writer::shared().release();
        writer_held_ = false;
    }
    if (dumper_) pcap_dump_close(dumper_);
    if (pcap_) pcap_close(pcap_);
    dumper_ = nullptr;
    pcap_ = nullptr;
    // Anything still pending can no longer be written.
    buffered_.clear();
    out_used_ = 0;
    final_bytes_ = 0;
}

void pcap_capture::fail(const std::string& reason) {
    release_file();
    throw std::runtime_error("pcap capture " + path_ + ": " + reason);
}

} // namespace tte::traces
