#include "cosim/scenario/input_check.h"

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace tte::cosim::detail {
namespace {

// Line and column (1-based, columns in bytes like yaml-cpp's marks) of byte `offset`.
source_pos position_of(const std::string& text, std::size_t offset) {
    source_pos p{1, 1};
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return p;
}

std::string hex(std::uint32_t v, int digits) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%0*X", digits, static_cast<unsigned>(v));
    return buf;
}

// YAML 1.2 c-printable: TAB, LF, CR, U+0020..U+007E, U+0085, U+00A0..U+D7FF, U+E000..U+FFFD,
// U+10000..U+10FFFF.
bool yaml_printable(std::uint32_t c) {
    return c == 0x09 || c == 0x0A || c == 0x0D || (c >= 0x20 && c <= 0x7E) || c == 0x85 ||
           (c >= 0xA0 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

// Decodes the UTF-8 sequence at text[i]; 0 if it is not valid (truncated, overlong, a
// surrogate, beyond U+10FFFF), else its length.
std::size_t decode_utf8(const std::string& text, std::size_t i, std::uint32_t& c) {
    const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[k]); };
    const std::uint8_t b0 = byte(i);
    std::size_t n;
    std::uint32_t min;
    if (b0 < 0x80) {
        c = b0;
        return 1;
    } else if ((b0 & 0xE0) == 0xC0) {
        n = 2, c = b0 & 0x1F, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
        n = 3, c = b0 & 0x0F, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
        n = 4, c = b0 & 0x07, min = 0x10000;
    } else {
        return 0;
    }
    if (i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        c = (c << 6) | (byte(i + k) & 0x3F);
    }
    if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return 0;
    return n;
}

// --- shape ---

struct shape_error {
    YAML::Mark mark;
    std::string path;
    std::string message;
};

// Counts while the parser runs; throws shape_error at the first limit exceeded.
class shape_counter : public YAML::EventHandler {
  public:
    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor, {1, 0}, ""); }
    void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
        node(mark, anchor, {1, value.size()}, value);
    }
    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        for (const frame& f : stack_)
            if (f.anchor == anchor)
                fail(mark, path(), "an alias inside the node it refers to: a scenario is a tree, not a cycle");
        node(mark, YAML::NullAnchor, anchor < sizes_.size() ? sizes_[anchor] : weight{1, 0}, "");
    }
    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(mark, anchor, false);
    }
    void OnSequenceEnd() override { close(); }
    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
        open(mark, anchor, true);
    }
    void OnMapEnd() override { close(); }

  private:
    // What a node costs whoever reads it: its nodes and the bytes of its scalars.
    struct weight {
        std::uint64_t nodes = 0, bytes = 0;
        weight& operator+=(const weight& o) {
            nodes += o.nodes;
            bytes += o.bytes;
            return *this;
        }
    };

    struct frame {
        bool map = false;
        std::size_t entries = 0;       // list elements, or map keys
        bool expect_key = true;        // map: the next node is a key
        std::string key;               // map: the current key
        YAML::anchor_t anchor = YAML::NullAnchor;
        weight size{1, 0};             // of it so far, itself included, aliases expanded
    };

    [[noreturn]] static void fail(const YAML::Mark& mark, std::string path, std::string message) {
        throw shape_error{mark, std::move(path), std::move(message)};
    }

    // Key path of the current node; of the innermost open list or map itself with `container`.
    std::string path(bool container = false) const {
        std::string p;
        const std::size_t n = container && !stack_.empty() ? stack_.size() - 1 : stack_.size();
        for (std::size_t i = 0; i < n; ++i) {
            const frame& f = stack_[i];
            if (f.map && !f.key.empty()) p = child_path(p, f.key);
            else if (!f.map && f.entries > 0) p = element_path(p, f.entries - 1);
        }
        return p;
    }

    // A node of weight `w` (one node, or an alias's whole node) begins; `scalar` is its text.
    void node(const YAML::Mark& mark, YAML::anchor_t anchor, weight w, const std::string& scalar) {
        if (!stack_.empty()) {
            frame& parent = stack_.back();
            if (!parent.map || parent.expect_key) {
                if (++parent.entries > scenario_limits::list_entries)
                    fail(mark, path(true),
                         std::string(parent.map ? "a map of more than " : "a list of more than ") +
                             std::to_string(scenario_limits::list_entries) + " entries (the limit)");
            }
            if (parent.map) {
                if (parent.expect_key) parent.key = scalar.empty() ? "?" : scalar;
                parent.expect_key = !parent.expect_key;
            }
            parent.size += w;
        }
        total_ += w;
        if (total_.nodes > scenario_limits::yaml_nodes)
            fail(mark, path(),
                 "more than " + std::to_string(scenario_limits::yaml_nodes) +
                     " YAML nodes, counting every alias as the node it repeats (the limit for a scenario file)");
        if (total_.bytes > scenario_limits::text_bytes)
            fail(mark, path(),
                 "more than " + std::to_string(scenario_limits::text_bytes) +
                     " bytes of values, counting every alias as the node it repeats (the limit for a scenario file)");
        if (anchor != YAML::NullAnchor) remember(anchor, w);
    }

    void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
        node(mark, YAML::NullAnchor, {1, 0}, "");
        if (stack_.size() + 1 > scenario_limits::nesting_depth)
            fail(mark, path(),
                 "lists and maps nested deeper than " + std::to_string(scenario_limits::nesting_depth) + " levels (the limit)");
        frame f;
        f.map = map;
        f.anchor = anchor;
        stack_.push_back(std::move(f));
    }

    void close() {
        const frame f = std::move(stack_.back());
        stack_.pop_back();
        if (f.anchor != YAML::NullAnchor) remember(f.anchor, f.size);
        if (!stack_.empty()) stack_.back().size += weight{f.size.nodes - 1, f.size.bytes};   // itself: counted at open
    }

    void remember(YAML::anchor_t anchor, weight w) {
        if (anchor >= sizes_.size()) sizes_.resize(anchor + 1, weight{1, 0});
        sizes_[anchor] = w;
    }

    std::vector<frame> stack_;
    std::vector<weight> sizes_;   // of each anchored node, aliases expanded, by anchor id
    weight total_;
};

source_pos pos_of_mark(const YAML::Mark& m) {
    return m.line >= 0 ? source_pos{m.line + 1, m.column + 1} : source_pos{};
}

} // namespace

bool check_text(const std::string& text, diagnostics& d) {
    if (text.size() > scenario_limits::file_bytes) {
        d.error(position_of(text, scenario_limits::file_bytes), "",
                "the file is larger than " + std::to_string(scenario_limits::file_bytes) +
                    " bytes (1 MiB), the limit for a scenario file");
        return false;
    }
    for (std::size_t i = 0; i < text.size();) {
        std::uint32_t c = 0;
        const std::size_t n = decode_utf8(text, i, c);
        if (n == 0) {
            d.error(position_of(text, i), "",
                    "byte 0x" + hex(static_cast<std::uint8_t>(text[i]), 2) +
                        " is not valid UTF-8: a scenario file must be UTF-8 text");
            return false;
        }
        if (!yaml_printable(c)) {
            d.error(position_of(text, i), "",
                    "character U+" + hex(c, 4) + " is not allowed in a YAML file (a control character)");
            return false;
        }
        i += n;
    }
    return true;
}

bool check_shape(const std::string& text, diagnostics& d) {
    std::istringstream in(text);
    shape_counter counter;
    try {
        YAML::Parser parser(in);
        parser.HandleNextDocument(counter);   // the first document, as YAML::Load reads it
    } catch (const shape_error& e) {
        d.error(pos_of_mark(e.mark), e.path, e.message);
        return false;
    } catch (const YAML::Exception& e) {
        d.error(pos_of_mark(e.mark), "", "invalid YAML: " + e.msg);
        return false;
    }
    return true;
}

} // namespace tte::cosim::detail
