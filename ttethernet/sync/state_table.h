#pragma once
// State machines as tables (style.md §3): one row per transition, {from, event, guard,
// to, action}, searched in order by one handle() function; the first row whose state and
// event match and whose guard holds is taken. The table prints itself as Markdown.
//
// A guard may explain itself: it writes the reason for the state change ("compressed IN
// popcount 6 >= 6") into `why` when it holds. Rows without a guard use guard_text; rows
// that stay in their state leave `why` empty unless their guard wrote it.
#include <cstddef>
#include <string>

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

// The first row that applies, or nullptr (the event is ignored in this state).
template <class Role, class Event, class Input, std::size_t N>
const transition<Role, Event, Input>* find_transition(const transition<Role, Event, Input> (&table)[N],
                                                      const Role& role, sync_state state, Event event,
                                                      const Input& in, std::string& why) {
    for (const auto& row : table) {
        if (row.from != state || row.event != event) continue;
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
