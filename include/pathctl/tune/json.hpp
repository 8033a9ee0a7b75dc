// SPDX-License-Identifier: MIT
// pathctl - a small JSON reader (RFC 8259) for the Params files of
// tune/params_json.hpp: values with the line they start on, numbers as
// double, objects with their members in file order, errors as "line L:
// what". Host-side code (it allocates).
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace pathctl {
namespace tune {

/// A JSON value: null, true/false, a number (as double), a string, an array
/// or an object (members in file order), with the line it starts on.
struct JsonValue {
  /// What the value is.
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind{Kind::null};  ///< what the value is
  bool boolean{false};    ///< the value of a boolean
  double number{0};       ///< the value of a number
  std::string string;     ///< the value of a string (UTF-8)
  std::vector<JsonValue> array;                            ///< the elements of an array
  std::vector<std::pair<std::string, JsonValue>> object;  ///< the members of an object, in file order
  int line{1};                                            ///< line of the text where the value starts (1-based)

  /// The member `key` of an object (the last one when repeated), or null.
  const JsonValue* find(const std::string& key) const noexcept {
    const JsonValue* hit = nullptr;
    for (const auto& m : object) {
      if (m.first == key) hit = &m.second;
    }
    return hit;
  }
};

namespace json_detail {

// A recursive-descent parser of RFC 8259 JSON, nesting limited to kMaxDepth.
class Parser {
 public:
  static constexpr int kMaxDepth = 64;
  explicit Parser(const std::string& text) : t_(text) {}

  bool parse(JsonValue& out, std::string& error) {
    skip();
    if (!value(out, 0)) {
      error = error_;
      return false;
    }
    skip();
    if (i_ != t_.size()) {
      error = at() + "text after the JSON value";
      return false;
    }
    return true;
  }

 private:
  std::string at() const { return "line " + std::to_string(line_) + ": "; }
  bool fail(const std::string& what) {
    if (error_.empty()) error_ = at() + what;
    return false;
  }
  void skip() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) {
      if (t_[i_] == '\n') ++line_;
      ++i_;
    }
  }
  bool literal(const char* word) {
    std::size_t n = 0;
    while (word[n] != '\0') ++n;
    if (t_.compare(i_, n, word) != 0) return fail("expected a JSON value");
    i_ += n;
    return true;
  }
  bool value(JsonValue& v, int depth) {
    if (depth > kMaxDepth) return fail("nesting deeper than 64 levels");
    v = JsonValue{};
    v.line = line_;
    if (i_ >= t_.size()) return fail("unexpected end of the text");
    const char c = t_[i_];
    if (c == '{') return object(v, depth);
    if (c == '[') return array(v, depth);
    if (c == '"') {
      v.kind = JsonValue::Kind::string;
      return string(v.string);
    }
    if (c == 't' || c == 'f') {
      v.kind = JsonValue::Kind::boolean;
      v.boolean = c == 't';
      return literal(c == 't' ? "true" : "false");
    }
    if (c == 'n') return literal("null");
    return number(v);
  }
  bool object(JsonValue& v, int depth) {
    v.kind = JsonValue::Kind::object;
    ++i_;
    skip();
    if (i_ < t_.size() && t_[i_] == '}') {
      ++i_;
      return true;
    }
    for (;;) {
      skip();
      if (i_ >= t_.size() || t_[i_] != '"') return fail("expected a member name in double quotes");
      std::string key;
      if (!string(key)) return false;
      skip();
      if (i_ >= t_.size() || t_[i_] != ':') return fail("expected ':' after member \"" + key + "\"");
      ++i_;
      skip();
      JsonValue m;
      if (!value(m, depth + 1)) return false;
      v.object.emplace_back(std::move(key), std::move(m));
      skip();
      if (i_ < t_.size() && t_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < t_.size() && t_[i_] == '}') {
        ++i_;
        return true;
      }
      return fail("expected ',' or '}' in an object");
    }
  }
  bool array(JsonValue& v, int depth) {
    v.kind = JsonValue::Kind::array;
    ++i_;
    skip();
    if (i_ < t_.size() && t_[i_] == ']') {
      ++i_;
      return true;
    }
    for (;;) {
      skip();
      JsonValue e;
      if (!value(e, depth + 1)) return false;
      v.array.push_back(std::move(e));
      skip();
      if (i_ < t_.size() && t_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < t_.size() && t_[i_] == ']') {
        ++i_;
        return true;
      }
      return fail("expected ',' or ']' in an array");
    }
  }
  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  bool hex4(unsigned& u) {
    u = 0;
    for (int k = 0; k < 4; ++k) {
      const int h = i_ < t_.size() ? hex(t_[i_]) : -1;
      if (h < 0) return fail("bad \\u escape in a string");
      u = u * 16 + unsigned(h);
      ++i_;
    }
    return true;
  }
  static void utf8(unsigned cp, std::string& out) {
    if (cp < 0x80) {
      out += char(cp);
    } else if (cp < 0x800) {
      out += char(0xC0 | (cp >> 6));
      out += char(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += char(0xE0 | (cp >> 12));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    } else {
      out += char(0xF0 | (cp >> 18));
      out += char(0x80 | ((cp >> 12) & 0x3F));
      out += char(0x80 | ((cp >> 6) & 0x3F));
      out += char(0x80 | (cp & 0x3F));
    }
  }
  bool string(std::string& out) {
    ++i_;  // the opening quote
    for (;;) {
      if (i_ >= t_.size()) return fail("a string does not end");
      const char c = t_[i_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return fail("a control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= t_.size()) return fail("a string does not end");
      const char e = t_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp < 0xDC00) {  // a surrogate pair
            unsigned lo = 0;
            if (t_.compare(i_, 2, "\\u") != 0) return fail("a lone surrogate in a \\u escape");
            i_ += 2;
            if (!hex4(lo)) return false;
            if (lo < 0xDC00 || lo >= 0xE000) return fail("a lone surrogate in a \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            return fail("a lone surrogate in a \\u escape");
          }
          utf8(cp, out);
          break;
        }
        default:
          return fail(std::string("bad escape \\") + e + " in a string");
      }
    }
  }
  bool number(JsonValue& v) {
    // The JSON grammar: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = i_;
    auto digits = [this]() {
      const std::size_t a = i_;
      while (i_ < t_.size() && t_[i_] >= '0' && t_[i_] <= '9') ++i_;
      return i_ > a;
    };
    if (i_ < t_.size() && t_[i_] == '-') ++i_;
    if (i_ < t_.size() && t_[i_] == '0') {
      ++i_;
    } else if (!digits()) {
      return fail("expected a JSON value");
    }
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      if (!digits()) return fail("a number needs digits after '.'");
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (!digits()) return fail("a number needs digits in its exponent");
    }
    double x = 0;
    const auto r = std::from_chars(t_.data() + start, t_.data() + i_, x);
    if (r.ec != std::errc() || !std::isfinite(x)) return fail("a number beyond the range of double");
    v.kind = JsonValue::Kind::number;
    v.number = x;
    return true;
  }

  const std::string& t_;
  std::size_t i_{0};
  int line_{1};
  std::string error_;
};

}  // namespace json_detail

/// Parses JSON text. Returns false and sets `error` ("line L: what") when
/// the text is not one JSON value (RFC 8259; nesting at most 64 levels).
inline bool parse_json(const std::string& text, JsonValue& out, std::string& error) {
  json_detail::Parser p(text);
  return p.parse(out, error);
}

}  // namespace tune
}  // namespace pathctl
