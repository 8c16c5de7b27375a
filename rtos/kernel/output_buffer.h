#pragma once
// The outputs of one job, held back until the job finishes (paper §3.2: the generated code
// runs in zero time, then the task delays itself for its WCET "to generate the outputs").
// Shared variables, messages and device writes are recorded in the order the task body
// issued them and published in that order. The buffers keep their capacity between jobs,
// so a task stops allocating after its first activations.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rtos/kernel/message_port.h"
#include "rtos/kernel/shared_memory.h"

namespace tte::rtos {

class output_buffer {
  public:
    enum class kind : std::uint8_t { variable, message, device };
    struct item {
        kind what;
        std::uint64_t key;      // var_id, message_id or bus address
        double value;           // variable
        std::uint32_t offset;   // message/device: bytes in the arena
        std::uint32_t size;
    };

    void clear() {
        items_.clear();
        bytes_.clear();
    }
    void variable(var_id v, double value) { items_.push_back({kind::variable, v, value, 0, 0}); }
    void message(message_id id, const void* data, std::size_t size) { add(kind::message, id, data, size); }
    void device(std::uint64_t address, const void* data, std::size_t size) { add(kind::device, address, data, size); }

    const std::vector<item>& items() const { return items_; }
    const std::uint8_t* bytes(const item& i) const { return bytes_.data() + i.offset; }
    bool empty() const { return items_.empty(); }

  private:
    void add(kind k, std::uint64_t key, const void* data, std::size_t size) {
        const auto offset = static_cast<std::uint32_t>(bytes_.size());
        const auto* p = static_cast<const std::uint8_t*>(data);
        bytes_.insert(bytes_.end(), p, p + size);
        items_.push_back({k, key, 0, offset, static_cast<std::uint32_t>(size)});
    }
    std::vector<item> items_;
    std::vector<std::uint8_t> bytes_;
};

} // namespace tte::rtos
