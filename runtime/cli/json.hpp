// A minimal JSON writer for the CLI's stdout contract: numbers at full precision.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

namespace adhroll::cli {

class Json {
 public:
  Json& open(char c) { sep(); out_ += c; first_ = true; return *this; }
  Json& close(char c) { out_ += c; first_ = false; return *this; }
  Json& key(const std::string& k) { sep(); str(k); out_ += ':'; first_ = true; return *this; }
  Json& num(double v) {
    sep();
    if (!std::isfinite(v)) { out_ += "null"; return *this; }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ += buf;
    return *this;
  }
  Json& integer(long long v) { sep(); out_ += std::to_string(v); return *this; }
  Json& boolean(bool v) { sep(); out_ += v ? "true" : "false"; return *this; }
  Json& string(const std::string& s) { sep(); str(s); return *this; }
  Json& field(const std::string& k, double v) { return key(k).num(v); }
  const std::string& text() const { return out_; }

 private:
  void sep() {
    if (!first_) out_ += ',';
    first_ = false;
  }
  void str(const std::string& s) {
    out_ += '"';
    for (char c : s) {
      if (c == '"' || c == '\\') { out_ += '\\'; out_ += c; }
      else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); out_ += b; }
      else out_ += c;
    }
    out_ += '"';
  }
  std::string out_;
  bool first_ = true;
};

}  // namespace adhroll::cli
