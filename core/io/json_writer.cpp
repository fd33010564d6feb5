#include "core/io/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace lockstep::core {

void JsonWriter::separate() {
  if (afterKey_) {
    afterKey_ = false;
    return;
  }
  if (needComma_) out_ += ',';
  if (pretty_ && depth_ > 0 && depth_ <= 2) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  } else if (needComma_) {
    out_ += ' ';
  }
}

JsonWriter& JsonWriter::beginObject() {
  separate();
  out_ += '{';
  ++depth_;
  needComma_ = false;
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  --depth_;
  if (pretty_ && needComma_ && depth_ < 2) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  }
  out_ += '}';
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  separate();
  out_ += '[';
  ++depth_;
  needComma_ = false;
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  --depth_;
  if (pretty_ && needComma_ && depth_ < 2) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  }
  out_ += ']';
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view k) {
  separate();
  out_ += quote(k);
  out_ += ": ";
  afterKey_ = true;
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view s) {
  separate();
  out_ += quote(s);
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double d) {
  separate();
  out_ += number(d);
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(bool b) {
  separate();
  out_ += b ? "true" : "false";
  needComma_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(long long i) {
  separate();
  out_ += std::to_string(i);
  needComma_ = true;
  return *this;
}

std::string JsonWriter::number(double d) {
  if (!std::isfinite(d)) return "null";
  if (d == std::floor(d) && std::fabs(d) < 1e15) return std::to_string(static_cast<long long>(d));
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, d);
  return std::string(buf, r.ptr);
}

std::string JsonWriter::quote(std::string_view s) {
  std::string o = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      case '\r':
        o += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x",
                        static_cast<unsigned>(static_cast<unsigned char>(c)));
          o += buf;
        } else {
          o += c;
        }
    }
  }
  o += '"';
  return o;
}

}  // namespace lockstep::core
