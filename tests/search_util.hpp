// hexcp tests: helpers for running searches and comparing meshes.
#pragma once

#include <algorithm>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/problem.hpp"
#include "search/driver.hpp"

namespace hexcp::test {

/// The sanitizer build checks memory safety on a lighter workload: the
/// heaviest instances of a test run only in the Release build.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif

inline std::string data(const std::string& name) {
  return std::string(HEXCP_SOURCE_DIR) + "/examples/data/" + name;
}

inline QuadMesh boundary(const std::string& name) {
  return QuadMesh::from_data(read_mesh(data(name)));
}

/// A mesh as a set of vertex sets, interior labels renumbered to the
/// smallest such form over all permutations (small interiors only).
using Canon = std::vector<std::vector<int>>;

inline Canon canonical(const std::vector<Hex>& hexes, int nb) {
  std::vector<int> interior;
  for (auto& h : hexes)
    for (int v : h)
      if (v >= nb) interior.push_back(v);
  std::sort(interior.begin(), interior.end());
  interior.erase(std::unique(interior.begin(), interior.end()), interior.end());
  std::vector<int> perm(interior.size());
  std::iota(perm.begin(), perm.end(), 0);
  Canon best;
  bool first = true;
  do {
    std::map<int, int> to;
    for (size_t i = 0; i < interior.size(); ++i) to[interior[i]] = nb + perm[i];
    Canon c;
    for (auto& h : hexes) {
      std::vector<int> s;
      for (int v : h) s.push_back(v >= nb ? to[v] : v);
      std::sort(s.begin(), s.end());
      c.push_back(s);
    }
    std::sort(c.begin(), c.end());
    if (first || c < best) best = c;
    first = false;
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

struct Found {
  SearchStats stats;
  std::vector<std::vector<Hex>> meshes;
  std::vector<int> interior;
};

/// Runs the search with these engine options, keeping the meshes.
inline Found search_with(const Problem& pb, const ModelOptions& mo, const SearchOptions& so,
                         bool keep = true) {
  Found f;
  std::mutex m;
  f.stats = run_search(pb, mo, so, [&](std::uint64_t, const std::vector<Hex>& h, int interior) {
    if (keep) {
      std::lock_guard<std::mutex> lock(m);
      f.meshes.push_back(h);
      f.interior.push_back(interior);
    }
    return true;
  });
  return f;
}

inline Found search(const Problem& pb, const ModelOptions& mo = {}, unsigned threads = 1,
                    bool keep = true, unsigned split = 64) {
  SearchOptions so;
  so.threads = threads;
  so.split = split;
  return search_with(pb, mo, so, keep);
}

/// The meshes as found (labels included), in no particular order: a
/// decomposed search replays the same paths, so it finds the same labels.
inline std::multiset<std::vector<Hex>> raw_meshes(const Found& f) {
  return {f.meshes.begin(), f.meshes.end()};
}

inline std::set<Canon> canonical_set(const Found& f, int nb) {
  std::set<Canon> s;
  for (auto& h : f.meshes) s.insert(canonical(h, nb));
  return s;
}

}  // namespace hexcp::test
