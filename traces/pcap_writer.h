#pragma once
// pcap capture of the frames seen at one port, or at all ports, of one device.
//
// Timestamp convention: every record carries the instant the FIRST bit of the frame (the
// start of the preamble) is on the wire at the captured port — for a transmission the
// instant it starts leaving the port (on_transmit's first_bit), for a reception the instant
// it starts arriving (on_receive's first_bit). Picoseconds are truncated to nanoseconds: the
// file is a nanosecond-precision pcap (magic 0xa1b23c4d), so ts.tv_usec holds nanoseconds.
//
// Records are the bytes of tte::encode_frame: destination MAC to FCS inclusive, no
// preamble/SFD; caplen = len = frame size incl. the 4-byte FCS. Link type DLT_EN10MB.
//
// Ordering: a reception is reported at its last bit, i.e. up to one frame wire time after
// its timestamp, so reports arrive out of timestamp order. Records wait in a small reorder
// buffer and are written only once they are older than (time of the latest hook − horizon);
// the caller passes horizon = the longest frame wire time on the slowest captured link
// (tte::frame_wire_time(max_frame_bytes, slowest rate)). File timestamps are then
// non-decreasing; a record that would break that (horizon too small) throws logic_error.
//
// Preemption: on_abort removes the pending record of the aborted transmission (same port,
// same frame object, same first_bit), so a preempted frame never appears in the capture;
// the peer never receives it either, so the capture shows exactly the frames that made it.
//
// Errors opening or writing the file throw std::runtime_error naming the file and the
// reason; the buffers are written on a thread of their own (background_writer), so a failed
// write is reported when the next buffer is full, or at the latest by flush() and close().
// Hooks after close() are ignored.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "traces/background_writer.h"
#include "ttethernet/core/observer.h"

// libpcap's handle types (pcap_t, pcap_dumper_t), declared here to keep pcap.h out of users.
struct pcap;
struct pcap_dumper;

namespace tte::traces {

class pcap_capture final : public tte::network_observer {
  public:
    // Captures port `port` of device `device` (indices as in `names`), or every port of the
    // device when `port` is empty. Throws std::invalid_argument for an unknown device/port or
    // a negative horizon, std::runtime_error if the file cannot be created.
    // `snaplen` > 0 keeps only the first snaplen bytes of each frame (like tcpdump -s); the
    // record's original length stays the frame size. `buffer_bytes`: the records collected
    // per write() (at least 64 KiB; see buffer_bytes_for()).
    pcap_capture(const std::string& path, const network_names& names, std::uint16_t device,
                 std::optional<std::uint16_t> port, ps_t reorder_horizon, std::uint32_t snaplen = 0,
                 std::size_t buffer_bytes = max_buffer_bytes);

    // Buffer sizes. A write() call has a high fixed cost on a virtual machine (star.yaml, four
    // captures of every port, 10 s: 45 ms with 64 KiB buffers, 41-42 ms with 256 KiB; 1 MiB
    // no better), but a large network has a thousand captures: buffer_bytes_for(n) shares a
    // budget of total_buffer_bytes among n captures, within [min_buffer_bytes, max_buffer_bytes].
    // Each capture holds two buffers of that size (one filling, one being written), so up to
    // twice the budget in all (1,089 captures at 1024 end systems: 136 MiB; two buffers of half
    // the size each measured no better, scale_1024 100 ms 1.54-3.78 s against 1.58-3.03 s).
    static constexpr std::size_t min_buffer_bytes = 64 * 1024;
    static constexpr std::size_t max_buffer_bytes = 256 * 1024;
    static constexpr std::size_t total_buffer_bytes = 64 * 1024 * 1024;
    static std::size_t buffer_bytes_for(std::size_t captures);
    ~pcap_capture() override;   // close(); errors are lost here, call close() to see them
    pcap_capture(const pcap_capture&) = delete;
    pcap_capture& operator=(const pcap_capture&) = delete;

    void on_transmit(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) override;
    void on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) override;
    void on_receive(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) override;
    // A reception with a bad FCS (corruption fault): recorded like one, with the FCS bytes
    // inverted so that Wireshark flags it (when the record holds the FCS, i.e. no snap length
    // cuts it off).
    void on_corrupt(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) override;
    void on_drop(port_id at, const frame& f, drop_reason why, ps_t when) override;
    void on_deliver(std::uint16_t device, const frame& f, ps_t when) override;

    // Writes every pending record and flushes the file. Meant for the end of a run: after a
    // mid-run flush, a reception already in progress when it was called may start before the
    // last record written, and its report then throws logic_error like a too-short horizon.
    void flush();
    // flush(), then closes the file. Idempotent.
    void close();

    const std::string& path() const { return path_; }
    bool is_open() const { return dumper_ != nullptr; }
    // Records final (older than the latest hook's time minus the horizon: no record to come
    // can go before them), in the file or still in the buffer; and the others.
    std::uint64_t records_written() const { return finalized_ + final_records(); }
    std::size_t records_pending() const { return buffered_.size() - final_records(); }
    std::uint64_t transmissions_aborted() const { return aborted_; }
    // Bytes held for records (the output buffer and the reorder index): stops growing once
    // the capture is warm.
    std::size_t buffer_bytes() const {
        return out_.capacity() + spare_.capacity() + buffered_.capacity() * sizeof(queued);
    }

  private:
    bool captures(port_id at) const;
    void add_record(port_id at, const frame& f, ps_t timestamp, bool is_transmit, bool corrupt = false);
    void advance(ps_t event_time) { now_ = std::max(now_, event_time); }
    std::size_t final_records() const;          // the first so many of buffered_
    void finalize(std::size_t records);         // the first `records` of buffered_ join the final prefix
    void drain(bool all);                       // the final records (or all) to the file; throws on a write error
    void wait_for_writes();                     // until the file has every byte submitted; sets write_errno_
    void check_file_error(const char* doing);
    void release_file();
    [[noreturn]] void fail(const std::string& reason);

    std::string path_;
    std::uint16_t device_;
    std::optional<std::uint16_t> port_;
    ps_t horizon_;
    std::uint32_t snaplen_;

    ::pcap* pcap_ = nullptr;           // pcap_t, "dead" handle that only formats records
    ::pcap_dumper* dumper_ = nullptr;  // pcap_dumper_t

    // Reorder buffer. Each record is encoded once, with its pcap header, straight into out_,
    // which holds the records in file order, sorted on (timestamp, arrival order), each
    // indexed in buffered_. Most records arrive in order (a transmission is reported at its
    // first bit) and go to the end with one comparison; a reception, up to one wire time
    // late, moves in front of the few records younger than it (their bytes move up). A record
    // is final once older than (latest hook time - horizon): nothing to come can go before
    // it. Which ones are final is looked up (a binary search) every index_batch records, not
    // at every hook; final records leave the index, their bytes stay in out_'s final prefix.
    // When the buffer is full its final records go to the file, the others move to its
    // start. Nothing is allocated per frame once warm, and a record that arrives in order is
    // not copied between encoding and write(): with every port of a large network captured,
    // a record kept elsewhere was out of the cache by the time it was written.
    struct queued {
        ps_t timestamp;
        const frame* source;     // the frame object reported, to match on_abort
        std::uint32_t offset;    // in out_
        std::uint32_t bytes;     // header and captured bytes
        port_id port;
        bool is_transmit;
    };
    std::vector<queued> buffered_;
    static constexpr std::size_t index_batch = 64;   // entries at which the final ones leave
    std::vector<std::uint8_t> out_;
    std::size_t out_used_ = 0;
    // The final records go to the file on the background writer's thread (see
    // background_writer.h), straight from out_: out_ and spare_ then change places, the
    // pending records moving to the start of the new out_. So one buffer fills while the
    // other is written; a buffer still being written when the other is full is waited for.
    std::vector<std::uint8_t> spare_;
    background_writer::channel channel_;
    bool writer_held_ = false;         // this capture is one of the writer's users

    ps_t now_ = 0;                     // latest hook time seen
    std::uint64_t finalized_ = 0;      // records out of the index: in the file or in [0, final_bytes_)
    std::size_t final_bytes_ = 0;      // out_'s prefix of final records no longer indexed
    std::uint64_t aborted_ = 0;
    int write_errno_ = 0;              // the first failed write's errno (as wait() last told); nothing is written after it
};

} // namespace tte::traces
