// hexcp — mesh core: readers and writers of mesh files.
#include "mesh/io.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <iterator>
#include <memory>
#include <ostream>
#include <sstream>
#include <string_view>
#include <vector>

#include "mesh/error.hpp"

namespace hexcp {

namespace {

// ---------------------------------------------------------------------------
// Shared helpers.

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

/// A token for a message: quoted, at most 40 characters, non-printable bytes
/// shown as '?', so that a binary file does not garble the terminal.
std::string quote(std::string_view s) {
  std::string r = "'";
  for (std::size_t i = 0; i < s.size() && i < 40; ++i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    r += std::isprint(c) ? static_cast<char>(c) : '?';
  }
  if (s.size() > 40) r += "...";
  return r + "'";
}

/// Whole token as an integer (no sign other than '-', nothing left over).
bool parse_int(std::string_view s, long long& v) {
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size();
}

enum class Real { Ok, Garbage, NotFinite };

/// Whole token as a real; a leading '+' is accepted. Overflow ("1e999"),
/// "inf" and "nan" are NotFinite.
Real parse_real(std::string_view s, double& v) {
  if (s.size() > 1 && s[0] == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (p != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return Real::Garbage;
  if (ec == std::errc::result_out_of_range) {
    // Underflow to a denormal/zero is harmless; overflow is not.
    return std::fabs(std::strtod(std::string(s).c_str(), nullptr)) == HUGE_VAL ? Real::NotFinite
                                                                               : Real::Ok;
  }
  return std::isfinite(v) ? Real::Ok : Real::NotFinite;
}

/// The whole stream as a string, without a UTF-8 byte-order mark at its
/// start (throws InputError on a read failure).
std::string slurp(std::istream& in, const std::string& name) {
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::ios_base::failure& e) {  // libstdc++ throws on read(2) errors
    throw InputError(where(name, 0) + "read error: " + e.code().message());
  }
  if (in.bad()) throw InputError(where(name, 0) + "read error");
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  return text;
}

/// Splits text into lines, dropping '\r' and '#' comments, and then into
/// whitespace-separated tokens. Used by the line-based formats (.obj, .off).
class LineReader {
 public:
  explicit LineReader(std::string text) : text_(std::move(text)) {}

  /// Next line with at least one token; false at end of file.
  bool next(std::vector<std::string_view>& tokens, int& line) {
    tokens.clear();
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view l(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (auto c = l.find('#'); c != std::string_view::npos) l = l.substr(0, c);
      split(l, tokens);
      if (!tokens.empty()) {
        line = last_line_ = line_;
        return true;
      }
    }
    return false;
  }
  /// Line of the last non-empty line returned (0 before any).
  int last_line() const { return last_line_; }

 private:
  static void split(std::string_view l, std::vector<std::string_view>& out) {
    std::size_t i = 0;
    while (i < l.size()) {
      while (i < l.size() && std::isspace(static_cast<unsigned char>(l[i]))) ++i;
      std::size_t j = i;
      while (j < l.size() && !std::isspace(static_cast<unsigned char>(l[j]))) ++j;
      if (j > i) out.push_back(l.substr(i, j - i));
      i = j;
    }
  }

  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0, last_line_ = 0;
};

/// Three coordinates from tokens[first..first+2] (InputError otherwise).
Vec3 parse_point(const std::vector<std::string_view>& t, std::size_t first, const std::string& name,
                 int line) {
  if (t.size() < first + 3)
    throw InputError(where(name, line) + "expected 3 coordinates, found " +
                     std::to_string(t.size() - first));
  double c[3];
  for (int k = 0; k < 3; ++k) {
    switch (parse_real(t[first + k], c[k])) {
      case Real::Ok:
        break;
      case Real::Garbage:
        throw InputError(where(name, line) + "expected a coordinate, found " + quote(t[first + k]));
      case Real::NotFinite:
        throw InputError(where(name, line) + "coordinate " + quote(t[first + k]) +
                         " is not a finite number");
    }
  }
  return {c[0], c[1], c[2]};
}

std::string range_error(const char* what, std::size_t element, long long index, long long lo,
                        long long hi) {
  return std::string(what) + " " + std::to_string(element + 1) + ": vertex index " +
         std::to_string(index) + " out of range " + std::to_string(lo) + ".." + std::to_string(hi);
}

// ---------------------------------------------------------------------------
// MEDIT .mesh: a token stream; each token remembers its line.

struct Token {
  std::string_view text;
  int line = 0;
};

class MeditReader {
 public:
  MeditReader(std::string text, const std::string& name) : text_(std::move(text)), name_(name) {
    data_.source = name;
  }

  MeshData read() {
    Token t;
    bool ended = false;
    while (!ended && next(t)) ended = section(t);
    if (!seen_vertices_) fail(0, "no Vertices section");
    // Elements read before the Vertices section are checked now.
    check_range(data_.quads, data_.quad_line, "quad");
    check_range(data_.hexes, data_.hex_line, "hex");
    if (!ended)
      fail(last_line_, "the file ends without End (it may have been cut short: a MEDIT file "
                       "ends with the keyword End)");
    return std::move(data_);
  }

 private:
  /// Reads the section that starts at keyword `t`; true at End.
  bool section(const Token& t) {
    const std::string key = lower(t.text);
    if (key == "end") return true;
    if (key == "meshversionformatted") {
      const long long v = integer("a version number", "MeshVersionFormatted");
      if (v < 1 || v > 4)
        fail(t.line, "MeshVersionFormatted " + std::to_string(v) + " is not supported");
    } else if (key == "dimension") {
      const long long d = integer("a dimension", "Dimension");
      if (d != 3)
        fail(t.line,
             "Dimension " + std::to_string(d) + " is not supported (hexcp needs Dimension 3)");
    } else if (key == "vertices") {
      read_vertices(t);
    } else if (key == "quadrilaterals") {
      read_elements<4>(t, "Quadrilaterals", "quad", seen_quads_, data_.quads, data_.quad_line);
    } else if (key == "hexahedra") {
      read_elements<8>(t, "Hexahedra", "hex", seen_hexes_, data_.hexes, data_.hex_line);
    } else if (int ints = skipped_arity(key); ints != 0) {
      skip_section(t, ints);
    } else if (std::isalpha(static_cast<unsigned char>(t.text[0]))) {
      fail(t.line, "unsupported section " + quote(t.text));
    } else {
      fail(t.line, "expected a section keyword, found " + quote(t.text));
    }
    return false;
  }

  [[noreturn]] void fail(int line, const std::string& msg) const {
    throw InputError(where(name_, line) + msg);
  }

  bool next(Token& t) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '#' &&
               !std::isspace(static_cast<unsigned char>(text_[pos_])))
          ++pos_;
        t = {std::string_view(text_.data() + start, pos_ - start), line_};
        last_line_ = line_;
        return true;
      }
    }
    return false;
  }

  /// Next token, or the end-of-file error. Inside a section's element list
  /// (total_ >= 0) the error says how many elements were read.
  Token need(const char* expected, const std::string& after) {
    Token t;
    if (next(t)) return t;
    if (total_ >= 0)
      fail(last_line_, "unexpected end of file in " + after + ": read " + std::to_string(done_) +
                           " of " + std::to_string(total_));
    fail(last_line_, "unexpected end of file after " + after + ": expected " + expected);
  }

  long long integer(const char* expected, const std::string& after, int* line = nullptr) {
    const Token t = need(expected, after);
    long long v;
    if (!parse_int(t.text, v))
      fail(t.line, std::string("expected ") + expected + ", found " + quote(t.text));
    if (line) *line = t.line;
    return v;
  }

  /// The element count after a section keyword.
  int count(const char* section) {
    total_ = -1;
    int line = 0;
    const long long n = integer("a count", section, &line);
    if (n < 0) fail(line, std::string(section) + ": negative count " + std::to_string(n));
    if (n > INT_MAX)
      fail(line, std::string(section) + ": count " + std::to_string(n) + " is too large");
    return static_cast<int>(n);
  }

  void begin_items(int n) {
    total_ = n;
    done_ = 0;
  }
  void end_items() { total_ = -1; }

  void duplicate(bool& seen, const Token& t, const char* section) {
    if (seen) fail(t.line, std::string("second ") + section + " section");
    seen = true;
  }

  void read_vertices(const Token& key) {
    duplicate(seen_vertices_, key, "Vertices");
    const int n = count("Vertices");
    data_.points.reserve(std::min(n, 1 << 20));
    data_.point_line.reserve(std::min(n, 1 << 20));
    begin_items(n);
    for (; done_ < n; ++done_) {
      double c[3];
      int first_line = 0;
      for (int k = 0; k < 3; ++k) {
        const Token t = need("a coordinate", "Vertices");
        if (k == 0) first_line = t.line;
        switch (parse_real(t.text, c[k])) {
          case Real::Ok:
            break;
          case Real::Garbage:
            fail(t.line, "expected a coordinate, found " + quote(t.text));
          case Real::NotFinite:
            fail(t.line, "vertex " + std::to_string(done_ + 1) + ": coordinate " + quote(t.text) +
                             " is not a finite number");
        }
      }
      integer("a reference number", "Vertices");
      data_.points.push_back({c[0], c[1], c[2]});
      data_.point_line.push_back(first_line);
    }
    end_items();
  }

  template <std::size_t K>
  void read_elements(const Token& key, const char* section, const char* what, bool& seen,
                     std::vector<std::array<int, K>>& out, std::vector<int>& lines) {
    duplicate(seen, key, section);
    const int n = count(section);
    out.reserve(std::min(n, 1 << 20));
    lines.reserve(std::min(n, 1 << 20));
    const long long nv = static_cast<long long>(data_.points.size());
    begin_items(n);
    for (; done_ < n; ++done_) {
      std::array<int, K> e{};
      int first_line = 0;
      for (std::size_t k = 0; k < K; ++k) {
        int line = 0;
        const long long v = integer("a vertex index", section, &line);
        if (k == 0) first_line = line;
        // With the vertices known, report a bad index at once; otherwise
        // check_range() does at the end.
        if (seen_vertices_ && (v < 1 || v > nv))
          fail(first_line, range_error(what, done_, v, 1, nv));
        if (v < INT_MIN + 1LL || v > INT_MAX)
          fail(first_line, std::string(what) + " " + std::to_string(done_ + 1) + ": vertex index " +
                               std::to_string(v) + " is too large");
        e[k] = static_cast<int>(v - 1);
      }
      integer("a reference number", section);
      out.push_back(e);
      lines.push_back(first_line);
    }
    end_items();
  }

  template <std::size_t K>
  void check_range(const std::vector<std::array<int, K>>& elems, const std::vector<int>& lines,
                   const char* what) const {
    const long long nv = static_cast<long long>(data_.points.size());
    for (std::size_t i = 0; i < elems.size(); ++i)
      for (int v : elems[i])
        if (v < 0 || v >= nv) fail(lines[i], range_error(what, i, v + 1LL, 1, nv));
  }

  /// Integers per element of the sections we skip (0: not one of them;
  /// negative: that many reals).
  static int skipped_arity(const std::string& key) {
    static const std::pair<const char*, int> table[] = {
        {"edges", 3},
        {"triangles", 4},
        {"tetrahedra", 5},
        {"pyramids", 6},
        {"prisms", 7},
        {"corners", 1},
        {"ridges", 1},
        {"requiredvertices", 1},
        {"requirededges", 1},
        {"requiredtriangles", 1},
        {"requiredquadrilaterals", 1},
        {"normalatvertices", 2},
        {"normalattrianglevertices", 3},
        {"normalatquadrilateralvertices", 3},
        {"tangentatvertices", 2},
        {"tangentatedges", 3},
        {"normals", -3},
        {"tangents", -3},
    };
    for (const auto& [name, n] : table)
      if (key == name) return n;
    return 0;
  }

  void skip_section(const Token& key, int arity) {
    const std::string section(key.text);
    const int n = count(section.c_str());
    begin_items(n);
    for (; done_ < n; ++done_) {
      if (arity > 0) {
        for (int k = 0; k < arity; ++k) integer("an integer", section);
      } else {
        for (int k = 0; k < -arity; ++k) {
          const Token t = need("a number", section);
          double x;
          if (parse_real(t.text, x) == Real::Garbage)
            fail(t.line, "expected a number, found " + quote(t.text));
        }
      }
    }
    end_items();
  }

  std::string text_;
  const std::string& name_;
  MeshData data_;
  std::size_t pos_ = 0;
  int line_ = 1, last_line_ = 0;
  long long total_ = -1, done_ = 0;  // progress through the current element list
  bool seen_vertices_ = false, seen_quads_ = false, seen_hexes_ = false;
};

// ---------------------------------------------------------------------------
// Writers: numbers go through std::to_chars (shortest exact form, no locale).

class LineWriter {
 public:
  explicit LineWriter(std::ostream& out) : out_(out) {}
  ~LineWriter() { flush(); }
  LineWriter& operator<<(std::string_view s) {
    buf_ += s;
    if (buf_.size() > (1 << 16)) flush();
    return *this;
  }
  LineWriter& operator<<(char c) { return *this << std::string_view(&c, 1); }
  LineWriter& operator<<(double x) { return num(x); }
  LineWriter& operator<<(long long x) { return num(x); }
  LineWriter& operator<<(int x) { return num(static_cast<long long>(x)); }
  LineWriter& operator<<(std::size_t x) { return num(static_cast<long long>(x)); }
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  template <class T>
  LineWriter& num(T x) {
    char tmp[64];
    auto [p, ec] = std::to_chars(tmp, tmp + sizeof tmp, x);
    (void)ec;  // 64 bytes always suffice
    return *this << std::string_view(tmp, static_cast<std::size_t>(p - tmp));
  }

  std::ostream& out_;
  std::string buf_;
};

void write_points(LineWriter& w, const MeshData& m, std::string_view prefix,
                  std::string_view suffix) {
  for (const Vec3& p : m.points) w << prefix << p.x << ' ' << p.y << ' ' << p.z << suffix;
}

void write_obj(std::ostream& out, const MeshData& m) {
  LineWriter w(out);
  w << "# hexcp\n";
  write_points(w, m, "v ", "\n");
  for (const Quad& q : m.quads)
    w << "f " << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
}

void write_off(std::ostream& out, const MeshData& m) {
  LineWriter w(out);
  w << "OFF\n" << m.points.size() << ' ' << m.quads.size() << " 0\n";
  write_points(w, m, "", "\n");
  for (const Quad& q : m.quads)
    w << "4 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
}

std::string errno_text(int e, const char* fallback) { return e ? std::strerror(e) : fallback; }

}  // namespace

// ---------------------------------------------------------------------------
// Public API.

MeshFormat format_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.find_last_of('.');
  const std::string ext = dot == std::string::npos || dot == 0 ? "" : lower(base.substr(dot));
  if (ext == ".mesh") return MeshFormat::Medit;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".vtk") return MeshFormat::Vtk;
  if (ext == ".meshb")
    throw InputError(where(path, 0) + "binary MEDIT (.meshb) is not supported; use ASCII .mesh");
  throw InputError(
      where(path, 0) +
      (ext.empty() ? std::string("no file extension") : "unknown file extension " + quote(ext)) +
      " (expected .mesh, .obj, .off or .vtk)");
}

MeshData read_mesh(const std::string& path) {
  const MeshFormat f = format_of(path);
  if (f == MeshFormat::Vtk)
    throw InputError(where(path, 0) +
                     "reading .vtk files is not supported (use .mesh, .obj or .off)");
  check_input_file(path);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(where(path, 0) + "cannot open: " + errno_text(errno, "unknown error"));
  switch (f) {
    case MeshFormat::Obj:
      return read_obj(in, path);
    case MeshFormat::Off:
      return read_off(in, path);
    default:
      return read_medit(in, path);
  }
}

MeshData read_medit(std::istream& in, const std::string& name) {
  return MeditReader(slurp(in, name), name).read();
}

MeshData read_obj(std::istream& in, const std::string& name) {
  LineReader lines(slurp(in, name));
  MeshData d;
  d.source = name;
  std::vector<std::string_view> t;
  int line = 0;
  while (lines.next(t, line)) {
    if (t[0] == "v") {
      d.points.push_back(parse_point(t, 1, name, line));  // a 4th (w) is ignored
      d.point_line.push_back(line);
    } else if (t[0] == "f") {
      if (t.size() != 5)
        throw InputError(where(name, line) + "face with " + std::to_string(t.size() - 1) +
                         " vertices: hexcp reads quadrilateral surfaces only");
      Quad q{};
      for (int k = 0; k < 4; ++k) {
        const std::string_view tok = t[k + 1];
        long long v;
        if (!parse_int(tok.substr(0, tok.find('/')), v))  // "a", "a/b", "a//c", "a/b/c"
          throw InputError(where(name, line) + "expected a vertex index, found " + quote(tok));
        const long long nv = static_cast<long long>(d.points.size());
        if (v == 0 || v < -nv || v > INT_MAX)
          throw InputError(where(name, line) + range_error("face", d.quads.size(), v,
                                                           v < 0 ? -nv : 1, v < 0 ? -1 : nv));
        q[k] = static_cast<int>(v < 0 ? nv + v : v - 1);  // negative: relative to the last vertex
      }
      d.quads.push_back(q);
      d.quad_line.push_back(line);
    }
    // Anything else (vn, vt, g, o, s, usemtl, mtllib, l, ...) is ignored.
  }
  if (d.points.empty()) throw InputError(where(name, 0) + "no vertices ('v' lines)");
  // Positive indices may refer to vertices defined later in the file.
  const long long nv = static_cast<long long>(d.points.size());
  for (std::size_t i = 0; i < d.quads.size(); ++i)
    for (int v : d.quads[i])
      if (v >= nv)
        throw InputError(where(name, d.quad_line[i]) + range_error("face", i, v + 1LL, 1, nv));
  return d;
}

namespace {

/// The .off header, [ST][C][N]OFF optionally followed by the counts, and
/// the counts 'vertices faces edges'; leaves the reader after them.
std::array<long long, 2> read_off_header(LineReader& lines, const std::string& name) {
  std::vector<std::string_view> t;
  int line = 0;
  auto fail = [&](int l, const std::string& msg) { throw InputError(where(name, l) + msg); };
  if (!lines.next(t, line)) fail(0, "empty file (expected an 'OFF' header)");
  std::string h = lower(t[0]);
  if (h.size() < 3 || h.compare(h.size() - 3, 3, "off") != 0)
    fail(line, "expected an 'OFF' header, found " + quote(t[0]));
  std::string prefix = h.substr(0, h.size() - 3);
  if (prefix.rfind("st", 0) == 0) prefix.erase(0, 2);
  if (!prefix.empty() && prefix[0] == 'c') prefix.erase(0, 1);
  if (!prefix.empty() && prefix[0] == 'n') prefix.erase(0, 1);
  if (!prefix.empty()) fail(line, "OFF variant " + quote(t[0]) + " is not supported");
  t.erase(t.begin());
  if (t.empty() && !lines.next(t, line))
    fail(lines.last_line(), "unexpected end of file: expected the counts");
  if (t.size() < 2) fail(line, "expected the counts 'vertices faces edges'");
  std::array<long long, 2> n{};
  for (int k = 0; k < 2; ++k) {
    if (!parse_int(t[k], n[k])) fail(line, "expected a count, found " + quote(t[k]));
    if (n[k] < 0) fail(line, "negative count " + std::to_string(n[k]));
    if (n[k] > INT_MAX) fail(line, "count " + std::to_string(n[k]) + " is too large");
  }
  return n;
}

/// One .off face line: '4 a b c d' over vertices 0..nv-1.
Quad read_off_face(const std::vector<std::string_view>& t, long long nv, std::size_t index,
                   const std::string& name, int line) {
  auto fail = [&](const std::string& msg) { throw InputError(where(name, line) + msg); };
  long long k;
  if (!parse_int(t[0], k)) fail("expected a vertex count, found " + quote(t[0]));
  if (k != 4)
    fail("face with " + std::to_string(k) + " vertices: hexcp reads quadrilateral surfaces only");
  if (t.size() < 5) fail("expected 4 vertex indices, found " + std::to_string(t.size() - 1));
  Quad q{};
  for (int j = 0; j < 4; ++j) {
    long long v;
    if (!parse_int(t[j + 1], v)) fail("expected a vertex index, found " + quote(t[j + 1]));
    if (v < 0 || v >= nv) fail(range_error("face", index, v, 0, nv - 1));
    q[j] = static_cast<int>(v);
  }
  return q;
}

}  // namespace

MeshData read_off(std::istream& in, const std::string& name) {
  LineReader lines(slurp(in, name));
  MeshData d;
  d.source = name;
  const auto [nv, nf] = read_off_header(lines, name);
  std::vector<std::string_view> t;
  int line = 0;
  auto need_line = [&](long long i, long long n, const char* what) {
    if (!lines.next(t, line))
      throw InputError(where(name, lines.last_line()) + "unexpected end of file: read " +
                       std::to_string(i) + " of " + std::to_string(n) + " " + what);
  };
  d.points.reserve(std::min(nv, 1LL << 20));
  for (long long i = 0; i < nv; ++i) {
    need_line(i, nv, "vertices");
    d.points.push_back(parse_point(t, 0, name, line));  // colours etc. after x y z are ignored
    d.point_line.push_back(line);
  }
  d.quads.reserve(std::min(nf, 1LL << 20));
  for (long long i = 0; i < nf; ++i) {
    need_line(i, nf, "faces");
    d.quads.push_back(read_off_face(t, nv, d.quads.size(), name, line));
    d.quad_line.push_back(line);
  }
  return d;  // anything after the faces is ignored
}

void write_medit(std::ostream& out, const MeshData& m) {
  LineWriter w(out);
  w << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << m.points.size() << '\n';
  write_points(w, m, "", " 0\n");
  if (!m.quads.empty()) {
    w << "\nQuadrilaterals\n" << m.quads.size() << '\n';
    for (const Quad& q : m.quads) {
      for (int v : q) w << v + 1 << ' ';
      w << "0\n";
    }
  }
  if (!m.hexes.empty()) {
    w << "\nHexahedra\n" << m.hexes.size() << '\n';
    for (const Hex& h : m.hexes) {
      for (int v : h) w << v + 1 << ' ';
      w << "0\n";
    }
  }
  w << "\nEnd\n";
}

void write_vtk(std::ostream& out, const MeshData& m) {
  constexpr int kVtkQuad = 9, kVtkHexahedron = 12;
  const std::size_t cells = m.quads.size() + m.hexes.size();
  LineWriter w(out);
  w << "# vtk DataFile Version 3.0\nhexcp\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  w << "POINTS " << m.points.size() << " double\n";
  write_points(w, m, "", "\n");
  w << "CELLS " << cells << ' ' << 5 * m.quads.size() + 9 * m.hexes.size() << '\n';
  for (const Quad& q : m.quads) {
    w << '4';
    for (int v : q) w << ' ' << v;
    w << '\n';
  }
  for (const Hex& h : m.hexes) {  // our order is VTK_HEXAHEDRON's
    w << '8';
    for (int v : h) w << ' ' << v;
    w << '\n';
  }
  w << "CELL_TYPES " << cells << '\n';
  for (std::size_t i = 0; i < m.quads.size(); ++i) w << kVtkQuad << '\n';
  for (std::size_t i = 0; i < m.hexes.size(); ++i) w << kVtkHexahedron << '\n';
}

void write_mesh(const std::string& path, const MeshData& m) {
  const MeshFormat f = format_of(path);
  if ((f == MeshFormat::Obj || f == MeshFormat::Off) && !m.hexes.empty())
    throw InputError(where(path, 0) + "cannot write " + std::to_string(m.hexes.size()) +
                     " hexahedra to a quadrilateral surface format (use .mesh or .vtk)");
  write_atomically(path, [&](std::ostream& out) {
    switch (f) {
      case MeshFormat::Medit:
        write_medit(out, m);
        break;
      case MeshFormat::Vtk:
        write_vtk(out, m);
        break;
      case MeshFormat::Obj:
        write_obj(out, m);
        break;
      case MeshFormat::Off:
        write_off(out, m);
        break;
    }
  });
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  static std::atomic<unsigned long> counter{0};
  const std::string tmp =
      path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  auto fail = [&](const std::string& reason) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write: " + reason);
  };

  errno = 0;
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) fail(errno_text(errno, "cannot create a temporary file"));
  try {
    fill(out);
  } catch (...) {
    // The fill function's own exception propagates; the target is untouched.
    out.close();
    std::remove(tmp.c_str());
    throw;
  }
  errno = 0;
  out.flush();
  if (!out) fail(errno_text(errno, "write error"));
  out.close();
  if (!out) fail(errno_text(errno, "write error"));

  // Make the data durable before the rename makes it visible.
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd < 0) fail(errno_text(errno, "cannot reopen the temporary file"));
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    fail(errno_text(e, "fsync failed"));
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(errno_text(errno, "rename failed"));
}

namespace {

/// What `path` is, for a message: "" if it is a regular file.
std::string not_a_file(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, a pipe or a socket)";
  return "";
}

/// Whether process `pid` is running (or cannot be told: then it counts as
/// running, and its files are left alone).
bool process_running(long pid) {
  if (pid <= 0 || pid > INT_MAX) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

/// For a write_atomically() temporary "TARGET.tmp.PID.N", the writer's pid; else -1.
long temporary_writer(const std::string& name) {
  const auto at = name.rfind(".tmp.");
  if (at == std::string::npos) return -1;
  const std::string rest = name.substr(at + 5);
  const auto dot = rest.find('.');
  long long pid = 0, n = 0;
  if (dot == std::string::npos || !parse_int(rest.substr(0, dot), pid) ||
      !parse_int(rest.substr(dot + 1), n) || pid <= 0 || n < 0)
    return -1;
  return static_cast<long>(pid);
}

}  // namespace

void check_input_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(where(path, 0) + "cannot open: " + errno_text(errno, "unknown error"));
  if (const std::string why = not_a_file(st); !why.empty()) throw InputError(where(path, 0) + why);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw InputError(where(path, 0) + "cannot open: " + errno_text(errno, "unknown error"));
  ::close(fd);
}

void check_output_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (const std::string why = not_a_file(st); !why.empty())
      throw std::runtime_error(path + ": cannot write: it " + why);
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : path.substr(0, std::max<std::size_t>(slash, 1));
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error(path + ": cannot write: No such file or directory (the folder " +
                             dir + " does not exist)");
}

void check_output_dir(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISDIR(st.st_mode))
    throw InputError(where(path, 0) + "exists and is not a directory");
}

TemporaryFiles remove_stale_temporaries(const std::string& dir, const std::string& prefix) {
  TemporaryFiles found;
  std::unique_ptr<DIR, int (*)(DIR*)> d(::opendir(dir.c_str()), ::closedir);
  if (!d) return found;
  std::vector<std::string> names;
  while (const dirent* e = ::readdir(d.get())) names.emplace_back(e->d_name);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const long pid = temporary_writer(name);
    if (pid < 0 || name.rfind(prefix, 0) != 0) continue;
    const std::string path = dir + "/" + name;
    if (process_running(pid)) {
      ++found.running;
      found.notes.push_back(path + ": a temporary file of process " + std::to_string(pid) +
                            ", which is running: left alone");
    } else if (std::remove(path.c_str()) == 0) {
      ++found.removed;
      found.notes.push_back(path + ": removed (a temporary file left by a run that was stopped "
                                   "while writing, process " + std::to_string(pid) + ")");
    }
  }
  return found;
}

}  // namespace hexcp
