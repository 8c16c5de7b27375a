#include "cosim/scenario/yaml_reader.h"

#include <algorithm>

#include "cosim/scenario/units.h"

namespace tte::cosim::detail {

source_pos pos_of(const YAML::Node& node) {
    if (!node.IsDefined()) return {};
    const YAML::Mark m = node.Mark();
    if (m.line < 0 || m.column < 0) return {};
    return {m.line + 1, m.column + 1};
}

std::string child_path(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

std::string element_path(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

// --- diagnostics ---

const std::pair<std::string, std::string>* diagnostics::override_for(const std::string& path) const {
    const std::pair<std::string, std::string>* found = nullptr;
    for (const auto& o : overrides_) {
        const std::string& p = o.first;
        const bool inside = path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                            (path[p.size()] == '.' || path[p.size()] == '[');
        if (path == p || inside) found = &o;   // the last override of a path is the one in effect
    }
    return found;
}

void diagnostics::error(const source_pos& pos, const std::string& path, std::string message) {
    if (full()) {
        ++dropped_;
        return;
    }
    diagnostic d;
    d.file = file_;
    if (const auto* o = override_for(path)) {
        d.path = "--set " + o->second;
    } else {
        d.line = pos.line;
        d.column = pos.column;
        d.path = path;
    }
    d.message = std::move(message);
    // Two checks may find the same problem (e.g. a VL and its route); say it once.
    for (const diagnostic& e : list_)
        if (e.line == d.line && e.column == d.column && e.path == d.path && e.message == d.message) return;
    list_.push_back(std::move(d));
}

std::vector<diagnostic> diagnostics::take() {
    if (dropped_ > 0) {
        // No position: it sorts first, where it is seen before the list it truncates.
        list_.push_back(diagnostic{file_, 0, 0, "", "more than " + std::to_string(scenario_limits::errors) +
                                                        " problems: only the first " + std::to_string(list_.size()) +
                                                        " found are listed"});
        dropped_ = 0;
    }
    return std::move(list_);
}

// --- shapes ---

std::string node_kind(const YAML::Node& node) {
    if (!node.IsDefined()) return "nothing";
    switch (node.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Scalar: {
        std::string s = node.Scalar();
        if (s.size() > 40) s = s.substr(0, 37) + "...";
        return "'" + s + "'";
    }
    default: return "nothing";
    }
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string did_you_mean(const std::string& key, const std::vector<const char*>& allowed) {
    std::string best;
    std::size_t best_distance = key.size() <= 3 ? 1 : 2;   // beyond this a hint is noise
    for (const char* a : allowed) {
        // The distance is at least the difference in length: skip the quadratic computation
        // for keys that cannot be close (a key may be a megabyte long).
        const std::size_t len = std::char_traits<char>::length(a);
        if ((key.size() > len ? key.size() - len : len - key.size()) > best_distance) continue;
        const std::size_t dist = edit_distance(key, a);
        if (dist <= best_distance && (best.empty() || dist < best_distance)) {
            best = a;
            best_distance = dist;
        }
    }
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string allowed_list(const std::vector<const char*>& allowed) {
    std::string out;
    for (const char* a : allowed) out += (out.empty() ? "" : ", ") + std::string(a);
    return out;
}

// An empty value's YAML mark points past it, so blame the key instead.
located make_child(const YAML::Node& value, std::string path, const source_pos& key_pos) {
    const source_pos vp = pos_of(value);
    const bool use_key = value.IsNull() || (vp.line == 0 && key_pos.line != 0);
    return located{value, std::move(path), use_key ? key_pos : vp, key_pos};
}

} // namespace

map_view::map_view(diagnostics& d, const located& node, std::initializer_list<const char*> allowed, const char* what)
    : map_view(d, node, std::vector<const char*>(allowed), what) {}

map_view::map_view(diagnostics& d, const located& node, const std::vector<const char*>& allowed, const char* what)
    : d_(d), self_(node) {
    if (!node.node.IsMap()) {
        d.error(node, std::string("expected ") + what + ", got " + node_kind(node.node));
        return;
    }
    valid_ = true;
    for (const auto& kv : node.node) {
        const source_pos key_pos = pos_of(kv.first);
        if (!kv.first.IsScalar()) {
            d.error(key_pos, node.path, "a key must be a plain name, got " + node_kind(kv.first));
            continue;
        }
        const std::string key = kv.first.Scalar();
        located child = make_child(kv.second, child_path(node.path, key), key_pos);
        if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
            if (d.full()) {
                d.error(key_pos, child.path, "");   // only counted: spare building the message
                continue;
            }
            const std::string shown = key.size() > 40 ? key.substr(0, 37) + "..." : key;
            d.error(key_pos, child.path,
                    "unknown key '" + shown + "'" + did_you_mean(key, allowed) + "; allowed: " + allowed_list(allowed));
            continue;
        }
        const auto first = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == key; });
        if (first != entries_.end()) {
            d.error(key_pos, child.path,
                    "duplicate key '" + key + "' (first at line " + std::to_string(first->second.key_pos.line) + ")");
            continue;
        }
        entries_.emplace_back(key, std::move(child));
    }
}

std::optional<located> map_view::get(const std::string& key) const {
    for (const auto& e : entries_)
        if (e.first == key) return e.second;
    return std::nullopt;
}

std::optional<located> map_view::require(const std::string& key) const {
    if (auto v = get(key)) return v;
    if (valid_) d_.error(self_.pos, child_path(self_.path, key), "missing required key '" + key + "'");
    return std::nullopt;
}

std::optional<std::vector<located>> read_list(diagnostics& d, const located& at, const char* what) {
    if (!at.node.IsSequence()) {
        d.error(at, std::string("expected ") + what + ", got " + node_kind(at.node));
        return std::nullopt;
    }
    std::vector<located> out;
    std::size_t i = 0;
    for (const auto& element : at.node) {
        const source_pos p = pos_of(element);
        // An empty element's mark is past it; the list's own position is the better guess.
        const source_pos use = element.IsNull() || p.line == 0 ? at.pos : p;
        out.push_back(located{element, element_path(at.path, i++), use, use});
    }
    return out;
}

// --- scalars ---

std::optional<std::string> read_scalar(diagnostics& d, const located& at, const char* what) {
    if (at.node.IsNull() || !at.node.IsDefined()) {
        d.error(at, std::string("missing value: expected ") + what);
        return std::nullopt;
    }
    if (!at.node.IsScalar()) {
        d.error(at, std::string("expected ") + what + ", got " + node_kind(at.node));
        return std::nullopt;
    }
    return at.node.Scalar();
}

std::optional<std::string> read_name(diagnostics& d, const located& at) {
    auto s = read_scalar(d, at, "a name");
    if (s && s->empty()) {
        d.error(at, "expected a name, got an empty string");
        return std::nullopt;
    }
    return s;
}

namespace {
template <typename T>
std::optional<T> report(diagnostics& d, const located& at, const parse_result<T>& r) {
    if (!r) {
        d.error(at, r.error);
        return std::nullopt;
    }
    return *r;
}
} // namespace

std::optional<ps_t> read_time(diagnostics& d, const located& at, bool allow_negative) {
    const auto s = read_scalar(d, at, "a time with a unit, e.g. '10 ms'");
    if (!s) return std::nullopt;
    return report(d, at, parse_time(*s, allow_negative));
}

std::optional<ps_t> read_positive_time(diagnostics& d, const located& at) {
    const auto t = read_time(d, at);
    if (t && *t <= 0) {
        d.error(at, "must be greater than 0");
        return std::nullopt;
    }
    return t;
}

std::optional<ps_t> read_time_at_least(diagnostics& d, const located& at, ps_t min, const char* why) {
    const auto t = read_positive_time(d, at);
    if (t && *t < min) {
        d.error(at, format_time(*t) + " is shorter than " + format_time(min) + ", " + why);
        return std::nullopt;
    }
    return t;
}

std::optional<std::uint64_t> read_rate(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "a rate with a unit, e.g. '100 Mbit/s'");
    if (!s) return std::nullopt;
    const auto r = report(d, at, parse_rate(*s));
    if (r && *r != 10'000'000 && *r != 100'000'000 && *r != 1'000'000'000) {
        d.error(at, "link rate must be 10, 100 or 1000 Mbit/s, got '" + *s + "'");
        return std::nullopt;
    }
    return r;
}

std::optional<std::uint64_t> read_size(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "a size with a unit, e.g. '128 B'");
    if (!s) return std::nullopt;
    return report(d, at, parse_size(*s));
}

std::optional<std::uint32_t> read_frame_size(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "a frame size with a unit, e.g. '64 B'");
    if (!s) return std::nullopt;
    const auto r = report(d, at, parse_size(*s));
    if (!r) return std::nullopt;
    if (*r < min_frame_bytes || *r > max_frame_bytes) {
        d.error(at, "frame size must be 64..1518 B (including FCS), got '" + *s + "'");
        return std::nullopt;
    }
    return static_cast<std::uint32_t>(*r);
}

std::optional<ps_t> read_length(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "a cable length with a unit, e.g. '20 m'");
    if (!s) return std::nullopt;
    return report(d, at, parse_length(*s));
}

std::optional<std::uint64_t> read_percent(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "a percentage, e.g. '35 %'");
    if (!s) return std::nullopt;
    return report(d, at, parse_percent(*s));
}

std::optional<double> read_ppm(diagnostics& d, const located& at, bool allow_negative) {
    const auto s = read_scalar(d, at, "a drift with a unit, e.g. '40 ppm'");
    if (!s) return std::nullopt;
    return report(d, at, parse_ppm(*s, allow_negative));
}

std::optional<std::uint64_t> read_integer(diagnostics& d, const located& at, std::uint64_t min, std::uint64_t max) {
    const auto s = read_scalar(d, at, "an integer");
    if (!s) return std::nullopt;
    const auto r = report(d, at, parse_integer(*s));
    if (r && (*r < min || *r > max)) {
        d.error(at, "must be in " + std::to_string(min) + ".." + std::to_string(max) + ", got '" + *s + "'");
        return std::nullopt;
    }
    return r;
}

std::optional<bool> read_bool(diagnostics& d, const located& at) {
    const auto s = read_scalar(d, at, "true or false");
    if (!s) return std::nullopt;
    if (*s == "true") return true;
    if (*s == "false") return false;
    d.error(at, "expected true or false, got '" + *s + "'");
    return std::nullopt;
}

std::optional<std::size_t> read_choice(diagnostics& d, const located& at, const std::vector<std::string>& names) {
    std::string expected;
    for (const auto& n : names) expected += (expected.empty() ? "" : " | ") + n;
    const auto s = read_scalar(d, at, expected.c_str());
    if (!s) return std::nullopt;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (*s == names[i]) return i;
    d.error(at, "unknown value '" + *s + "' (expected " + expected + ")");
    return std::nullopt;
}

std::optional<std::vector<std::pair<std::string, located>>> read_names(diagnostics& d, const located& at,
                                                                       bool* all_good) {
    std::vector<std::pair<std::string, located>> out;
    if (all_good) *all_good = true;
    const auto fail = [&]() -> std::optional<std::vector<std::pair<std::string, located>>> {
        if (all_good) *all_good = false;
        return std::nullopt;
    };
    if (at.node.IsScalar()) {
        auto n = read_name(d, at);
        if (!n) return fail();
        out.emplace_back(*n, at);
        return out;
    }
    if (!at.node.IsSequence()) {
        d.error(at, "expected a device name or a list of names, got " + node_kind(at.node));
        return fail();
    }
    const auto items = read_list(d, at);
    if (items->empty()) {
        d.error(at, "expected at least one name, got an empty list");
        return fail();
    }
    for (const located& item : *items) {
        if (auto n = read_name(d, item)) out.emplace_back(*n, item);
        else if (all_good) *all_good = false;
    }
    return out;
}

// --- overrides ---

namespace {

// One step of an override key: a map key / element name, or an explicit [index].
struct key_step {
    std::string name;
    std::optional<std::size_t> index;
};

// "network.virtual_links[2].offset" -> network, virtual_links, [2], offset.
std::optional<std::vector<key_step>> split_key(const std::string& key) {
    std::vector<key_step> steps;
    std::size_t i = 0;
    while (i <= key.size()) {
        const std::size_t dot = key.find('.', i);
        const std::string part = key.substr(i, dot == std::string::npos ? std::string::npos : dot - i);
        const std::size_t bracket = part.find('[');
        const std::string name = part.substr(0, bracket);
        if (!name.empty()) steps.push_back({name, std::nullopt});
        else if (bracket == std::string::npos) return std::nullopt;   // empty component
        for (std::size_t b = bracket; b != std::string::npos;) {
            const std::size_t close = part.find(']', b);
            if (close == std::string::npos || close == b + 1) return std::nullopt;
            const auto n = parse_integer(part.substr(b + 1, close - b - 1));
            if (!n) return std::nullopt;
            steps.push_back({"", static_cast<std::size_t>(*n)});
            b = close + 1;
            if (b == part.size()) break;
            if (part[b] != '[') return std::nullopt;
        }
        if (dot == std::string::npos) break;
        i = dot + 1;
    }
    if (steps.empty()) return std::nullopt;
    return steps;
}

std::optional<std::string> scalar_child(const YAML::Node& map, const char* key) {
    if (!map.IsMap()) return std::nullopt;
    for (const auto& kv : map)
        if (kv.first.IsScalar() && kv.first.Scalar() == key && kv.second.IsScalar()) return kv.second.Scalar();
    return std::nullopt;
}

// The element of `seq` addressed by `name`: its `name`, its `id` (compared as integers),
// else a plain index.
std::optional<std::size_t> find_element(const YAML::Node& seq, const std::string& name) {
    const auto wanted_id = parse_integer(name);
    std::size_t i = 0;
    for (const auto& element : seq) {
        if (scalar_child(element, "name") == name) return i;
        if (const auto id = scalar_child(element, "id"); id && wanted_id) {
            const auto parsed = parse_integer(*id);
            if (parsed && *parsed == *wanted_id) return i;
        }
        ++i;
    }
    if (wanted_id && name.find_first_not_of("0123456789") == std::string::npos && *wanted_id < seq.size())
        return static_cast<std::size_t>(*wanted_id);
    return std::nullopt;
}

// A handle to element `index` of a sequence (a handle into the tree, so assigning to it
// replaces the element).
YAML::Node element_at(const YAML::Node& seq, std::size_t index) {
    std::size_t i = 0;
    for (const auto& element : seq)
        if (i++ == index) return element;
    return YAML::Node(YAML::NodeType::Undefined);
}

std::optional<YAML::Node> map_child(const YAML::Node& map, const std::string& key) {
    for (const auto& kv : map)
        if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
    return std::nullopt;
}

// The value as a node: a flow list/map ("[a, b]") is parsed as YAML, anything else is
// taken literally as a scalar.
std::optional<YAML::Node> override_value(const std::string& value, std::string& error) {
    if (!value.empty() && (value.front() == '[' || value.front() == '{')) {
        try {
            return YAML::Load(value);
        } catch (const std::exception& e) {
            const auto* pe = dynamic_cast<const YAML::Exception*>(&e);
            error = "value '" + value + "' does not parse: " + (pe ? pe->msg : std::string(e.what()));
            return std::nullopt;
        }
    }
    return YAML::Node(value);
}

void apply_override(YAML::Node& root, const std::string& key, const std::string& value, diagnostics& d) {
    const std::string where = "--set " + key;
    const auto fail = [&](const std::string& message) { d.error(source_pos{}, where, message); };
    const auto steps = split_key(key);
    if (!steps) return fail("malformed key '" + key + "' (expected e.g. network.devices.switch1.latency)");
    std::string error;
    const auto new_value = override_value(value, error);
    if (!new_value) return fail(error);

    YAML::Node cur(root);
    std::string path;
    for (std::size_t i = 0; i < steps->size(); ++i) {
        const key_step& step = (*steps)[i];
        const bool last = i + 1 == steps->size();
        const std::string here = path.empty() ? "the top level" : path;
        if (cur.IsSequence()) {
            const auto index = step.index ? step.index : find_element(cur, step.name);
            if (!index || *index >= cur.size())
                return fail("no element " + (step.index ? "[" + std::to_string(*step.index) + "]" : "'" + step.name + "'") +
                            " in " + here + " (address an element by its name, id or index)");
            path = element_path(path, *index);
            YAML::Node next = element_at(cur, *index);
            if (last) {
                next = *new_value;
                break;
            }
            cur.reset(next);
        } else if (cur.IsMap() && !step.index) {
            const std::string child = child_path(path, step.name);
            auto next = map_child(cur, step.name);
            if (last) {
                if (next) *next = *new_value;
                else cur[step.name] = *new_value;
                path = child;
                break;
            }
            if (!next) return fail("there is no '" + step.name + "' in " + here);
            path = child;
            cur.reset(*next);
        } else {
            return fail(here + " is " + node_kind(cur) + ", so it has no '" +
                        (step.index ? "[" + std::to_string(*step.index) + "]" : step.name) + "'");
        }
    }
    d.add_override(path, key);
}

} // namespace

void apply_overrides(YAML::Node& root, const std::vector<std::pair<std::string, std::string>>& overrides,
                     diagnostics& d) {
    for (const auto& [key, value] : overrides) apply_override(root, key, value, d);
}

} // namespace tte::cosim::detail
