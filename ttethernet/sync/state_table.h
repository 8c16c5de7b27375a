#pragma once
// State machines as tables (style.md §3): one row per transition, {from, event, guard,
// to, action}, searched in order by one handle() function; the first row whose state and
// event match and whose guard holds is taken. The table prints itself as Markdown.
//
// A guard may explain itself: it writes the reason for the state change ("compressed IN
// popcount 6 >= 6") into `why` when it holds. Rows without a guard use guard_text; rows
// that stay in their state leave `why` empty unless their guard wrote it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ttethernet/sync/sync_types.h"

namespace tte {

template <class Role, class Event, class Input>
struct transition {
    using guard_fn = bool (*)(const Role&, const Input&, std::string& why);
    using action_fn = void (*)(Role&, const Input&);

    sync_state from;
    Event event;
    const char* guard_text;   // for the table and as the default reason; "" = always
    guard_fn guard;           // nullptr = always
    sync_state to;            // == from: stay (no state change is reported)
    const char* action_text;
    action_fn action;         // nullptr = nothing to do
};

// The rows of a table for each (state, event), in table order: handle() runs for every PCF
// and cyclic event, and looks at only the rows that can apply instead of all of them.
template <class Row, std::size_t N>
class transition_index {
  public:
    explicit transition_index(const Row (&table)[N]) : table_(table) {
        for (std::size_t i = 0; i < N; ++i) {
            const std::size_t k = key(table[i].from, table[i].event);
            if (k >= rows_.size()) rows_.resize(k + 1);
            rows_[k].push_back(static_cast<std::uint16_t>(i));
        }
    }
    bool indexes(const Row (&table)[N]) const { return table_ == &table[0]; }
    template <class Event>
    const std::vector<std::uint16_t>& rows(sync_state s, Event e) const {
        const std::size_t k = key(s, e);
        return k < rows_.size() ? rows_[k] : none_;
    }

  private:
    template <class Event>
    static std::size_t key(sync_state s, Event e) {
        return static_cast<std::size_t>(s) * 256 + static_cast<std::size_t>(e);
    }
    const Row* table_;
    std::vector<std::vector<std::uint16_t>> rows_;
    std::vector<std::uint16_t> none_;
};

// The first row that applies, or nullptr (the event is ignored in this state).
template <class Role, class Event, class Input, std::size_t N>
const transition<Role, Event, Input>* find_transition(const transition<Role, Event, Input> (&table)[N],
                                                      const Role& role, sync_state state, Event event,
                                                      const Input& in, std::string& why) {
    using row_t = transition<Role, Event, Input>;
    // One table per role type in practice; a second table of the same type gets its own index.
    static transition_index<row_t, N> index(table);
    if (!index.indexes(table)) index = transition_index<row_t, N>(table);
    for (const std::uint16_t i : index.rows(state, event)) {
        const row_t& row = table[i];
        why.clear();
        if (row.guard && !row.guard(role, in, why)) continue;
        // The reason is only ever read for a state change; a "stay" row (the common case, every
        // PCF and cyclic event in SYNC/STABLE) builds no string.
        if (why.empty() && row.to != row.from) why = row.guard_text;
        return &row;
    }
    return nullptr;
}

// A Markdown table cell: "–" when empty, '|' escaped (guards like "|CP - pit| <= AW/2").
inline std::string markdown_cell(const char* text) {
    if (text == nullptr || text[0] == '\0') return "–";
    std::string cell;
    for (const char* c = text; *c != '\0'; ++c) {
        if (*c == '|') cell += '\\';
        cell += *c;
    }
    return cell;
}

template <class Role, class Event, class Input, std::size_t N>
std::string transition_table_markdown(const transition<Role, Event, Input> (&table)[N],
                                      const char* (*event_name)(Event)) {
    std::string md = "| # | From | Event | Guard | To | Action |\n|---|---|---|---|---|---|\n";
    std::size_t i = 0;
    for (const auto& row : table) {
        md += "| " + std::to_string(++i) + " | " + to_string(row.from) + " | " + markdown_cell(event_name(row.event)) +
              " | " + markdown_cell(row.guard_text) + " | " + (row.to == row.from ? "(stay)" : to_string(row.to)) +
              " | " + markdown_cell(row.action_text) + " |\n";
    }
    return md;
}

} // namespace tte
