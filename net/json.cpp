#include "net/json.hpp"

#include "core/io/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace lockstep::net {

const Json* Json::find(std::string_view key) const {
  for (const auto& [k, v] : members_)
    if (k == key) return &v;
  return nullptr;
}

std::optional<double> Json::number() const {
  if (type_ != Type::Number) return std::nullopt;
  return number_;
}

std::optional<std::string_view> Json::string() const {
  if (type_ != Type::String) return std::nullopt;
  return std::string_view(string_);
}

std::optional<bool> Json::boolean() const {
  if (type_ != Type::Bool) return std::nullopt;
  return bool_;
}

class JsonParser {
 public:
  JsonParser(std::string_view text, int maxDepth) : s_(text), maxDepth_(maxDepth) {}

  std::optional<Json> document(std::string* error) {
    Json v;
    skip();
    if (!value(v, 0)) return fail(error);
    skip();
    if (i_ != s_.size()) {
      why_ = "text after the value";
      return fail(error);
    }
    return v;
  }

 private:
  std::optional<Json> fail(std::string* error) const {
    if (error) *error = why_ + " at offset " + std::to_string(i_);
    return std::nullopt;
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  bool literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) {
      why_ = "unexpected character";
      return false;
    }
    i_ += word.size();
    return true;
  }
  bool value(Json& v, int depth) {
    if (depth > maxDepth_) {
      why_ = "nested too deep";
      return false;
    }
    if (i_ >= s_.size()) {
      why_ = "unexpected end";
      return false;
    }
    switch (s_[i_]) {
      case '{':
        return object(v, depth);
      case '[':
        return array(v, depth);
      case '"':
        v.type_ = Json::Type::String;
        return string(v.string_);
      case 't':
        v.type_ = Json::Type::Bool;
        v.bool_ = true;
        return literal("true");
      case 'f':
        v.type_ = Json::Type::Bool;
        return literal("false");
      case 'n':
        return literal("null");
      default:
        return number(v);
    }
  }
  bool object(Json& v, int depth) {
    v.type_ = Json::Type::Object;
    ++i_;
    skip();
    if (i_ < s_.size() && s_[i_] == '}') {
      ++i_;
      return true;
    }
    for (;;) {
      skip();
      std::string key;
      if (i_ >= s_.size() || s_[i_] != '"') {
        why_ = "expected a member name";
        return false;
      }
      if (!string(key)) return false;
      skip();
      if (i_ >= s_.size() || s_[i_] != ':') {
        why_ = "expected ':'";
        return false;
      }
      ++i_;
      skip();
      Json member;
      if (!value(member, depth + 1)) return false;
      v.members_.emplace_back(std::move(key), std::move(member));
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == '}') {
        ++i_;
        return true;
      }
      why_ = "expected ',' or '}'";
      return false;
    }
  }
  bool array(Json& v, int depth) {
    v.type_ = Json::Type::Array;
    ++i_;
    skip();
    if (i_ < s_.size() && s_[i_] == ']') {
      ++i_;
      return true;
    }
    for (;;) {
      skip();
      Json item;
      if (!value(item, depth + 1)) return false;
      v.items_.push_back(std::move(item));
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == ']') {
        ++i_;
        return true;
      }
      why_ = "expected ',' or ']'";
      return false;
    }
  }
  static int hex(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }
  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  bool unicodeEscape(unsigned& cp) {
    if (i_ + 4 > s_.size()) {
      why_ = "short \\u escape";
      return false;
    }
    cp = 0;
    for (int k = 0; k < 4; ++k) {
      const int h = hex(s_[i_++]);
      if (h < 0) {
        why_ = "bad \\u escape";
        return false;
      }
      cp = cp * 16 + static_cast<unsigned>(h);
    }
    return true;
  }
  bool string(std::string& out) {
    ++i_;  // the opening quote
    while (i_ < s_.size()) {
      const char c = s_[i_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) {
        why_ = "control character in a string";
        return false;
      }
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) break;
      const char e = s_[i_++];
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned cp = 0;
          if (!unicodeEscape(cp)) return false;
          if (cp >= 0xD800 && cp < 0xDC00 && i_ + 6 <= s_.size() && s_[i_] == '\\' &&
              s_[i_ + 1] == 'u') {
            i_ += 2;
            unsigned low = 0;
            if (!unicodeEscape(low)) return false;
            if (low >= 0xDC00 && low < 0xE000)
              cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          utf8(out, cp);
          break;
        }
        default:
          why_ = "bad escape";
          return false;
      }
    }
    why_ = "unterminated string";
    return false;
  }
  bool number(Json& v) {
    const std::size_t start = i_;
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    auto digits = [&] {
      const std::size_t d = i_;
      while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      return i_ > d;
    };
    if (!digits()) {
      why_ = "unexpected character";
      return false;
    }
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (!digits()) {
        why_ = "bad number";
        return false;
      }
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (!digits()) {
        why_ = "bad number";
        return false;
      }
    }
    double d = 0.0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + i_, d);
    if (r.ec == std::errc::result_out_of_range) {
      // 1e999 and the like: the wire's infinities.
      d = s_[start] == '-' ? -std::numeric_limits<double>::infinity()
                           : std::numeric_limits<double>::infinity();
    } else if (r.ec != std::errc()) {
      why_ = "bad number";
      return false;
    }
    v.type_ = Json::Type::Number;
    v.number_ = d;
    return true;
  }

  std::string_view s_;
  int maxDepth_;
  std::size_t i_ = 0;
  std::string why_;
};

std::optional<Json> Json::parse(std::string_view text, std::string* error, int maxDepth) {
  return JsonParser(text, maxDepth).document(error);
}

std::string jsonQuote(std::string_view s) {
  return core::JsonWriter::quote(s);
}

std::string jsonExact(double d) {
  if (std::isnan(d)) return "null";
  if (std::isinf(d)) return d > 0 ? "1e999" : "-1e999";
  return core::JsonWriter::number(d);  // the shortest text that reads back as d
}

}  // namespace lockstep::net
