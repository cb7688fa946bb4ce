// hexcp — the command: a minimal JSON object writer (one line, keys in
// insertion order).
#pragma once

#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace hexcp::app {

std::string json_escape(const std::string& s);
inline std::string quote(const std::string& s) {
  std::string o(1, '"');
  o += json_escape(s);
  o += '"';
  return o;
}

class Json {
 public:
  Json& raw(const std::string& k, const std::string& v) {
    items_.emplace_back(k, v);
    return *this;
  }
  Json& str(const std::string& k, const std::string& v) { return raw(k, quote(v)); }
  Json& num(const std::string& k, long long v) { return raw(k, std::to_string(v)); }
  Json& unum(const std::string& k, std::uint64_t v) { return raw(k, std::to_string(v)); }
  Json& real(const std::string& k, double v) {
    if (!std::isfinite(v)) return raw(k, "null");
    std::ostringstream o;
    o.precision(6);
    o << v;
    return raw(k, o.str());
  }
  Json& boolean(const std::string& k, bool v) { return raw(k, v ? "true" : "false"); }
  Json& null(const std::string& k) { return raw(k, "null"); }
  /// -1 becomes null.
  Json& num_or_null(const std::string& k, long long v) { return v < 0 ? null(k) : num(k, v); }
  Json& strs(const std::string& k, const std::vector<std::string>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += quote(v[i]);
    }
    return raw(k, s + "]");
  }
  template <class T>
  Json& nums(const std::string& k, const std::vector<T>& v) {
    return raw(k, num_list(v));
  }
  /// A list of lists of numbers.
  template <class T>
  Json& num_lists(const std::string& k, const std::vector<std::vector<T>>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += num_list(v[i]);
    }
    return raw(k, s + "]");
  }
  Json& object(const std::string& k, const Json& o) { return raw(k, o.dump()); }
  std::string dump() const {
    std::string s = "{";
    for (size_t i = 0; i < items_.size(); ++i) {
      if (i) s += ',';
      s += quote(items_[i].first);
      s += ':';
      s += items_[i].second;
    }
    return s + "}";
  }

 private:
  template <class T>
  static std::string num_list(const std::vector<T>& v) {
    std::string s = "[";
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += std::to_string(v[i]);
    }
    return s + "]";
  }
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace hexcp::app
