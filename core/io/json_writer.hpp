#pragma once

#include <string>
#include <string_view>

namespace lockstep::core {

/// A minimal streaming JSON writer: objects, arrays, strings, numbers, booleans (the CLI's
/// output and the agents' message traces).
/// The caller nests begin/end calls correctly; keys are written only inside objects.
class JsonWriter {
 public:
  explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& value(double d);
  JsonWriter& value(bool b);
  JsonWriter& value(long long i);
  JsonWriter& value(std::size_t i) { return value(static_cast<long long>(i)); }

  /// Compact (one line per element of the outermost array) text.
  [[nodiscard]] const std::string& str() const { return out_; }

  /// Shortest decimal text that reads back as `d` ("6", "0.5"); integers without ".0".
  static std::string number(double d);
  static std::string quote(std::string_view s);

 private:
  void separate();
  std::string out_;
  bool pretty_;
  bool needComma_ = false;
  bool afterKey_ = false;
  int depth_ = 0;
};

}  // namespace lockstep::core
