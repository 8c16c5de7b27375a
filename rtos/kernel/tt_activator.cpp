#include "rtos/kernel/tt_activator.h"

namespace tte::rtos {

tt_activator::tt_activator(std::vector<schedule_entry> table) : table_(std::move(table)) {
    entries_.reserve(table_.size());
    for (const schedule_entry& e : table_) entries_.push_back({e, never});
}

void tt_activator::start(ps_t from) {
    for (entry& e : entries_) {
        // The first offset + k * period >= from.
        if (from <= e.cfg.offset) {
            e.next = e.cfg.offset;
            continue;
        }
        const ps_t k = (from - e.cfg.offset + e.cfg.period - 1) / e.cfg.period;
        e.next = e.cfg.offset + k * e.cfg.period;
    }
    update_next();
}

void tt_activator::update_next() {
    next_ = never;
    for (const entry& e : entries_)
        if (e.next < next_) next_ = e.next;
}

} // namespace tte::rtos
