// hexcp — simplify: a mesh made smaller by remeshing cavities (thesis 4.2).
#include "simplify/cavity_simplify.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <random>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "geometry/untangle.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "simplify/cavity.hpp"
#include "simplify/cavity_remesh.hpp"
#include "simplify/step_geometry.hpp"

namespace hexcp {

namespace {

using Clock = std::chrono::steady_clock;

struct Candidate {
  std::vector<int> hexes;
  CavitySeed seed = CavitySeed::Hexahedron;
  bool compact = false;  ///< grown by the hexahedra sharing the most faces
};

/// A cavity selected and ready to be searched, with the mesh's version it
/// was taken from.
struct Job {
  Candidate c;
  CavitySurface s;
  QuadMesh sphere;
  Problem::OutsidePairs context;
  std::uint64_t version = 0;
};

/// The run: workers each select a cavity (under the lock), search it (each
/// its own Problem: no shared state), and put a result in place (under the
/// lock) if the mesh has not changed since it was selected (else the result
/// is dropped as stale: another worker's replacement changed the hexahedra).
class Simplifier {
 public:
  Simplifier(const QuadMesh& boundary, SimplifyMesh mesh, const SimplifyOptions& opt, SimplifyStats* st,
             const SimplifyCallback& on_better)
      : b_(boundary), m_(std::move(mesh)), opt_(opt), st_(*st), on_better_(on_better), rng_(opt.seed),
        index_(m_.hexes, m_.num_vertices), size_(std::max(2, opt.min_cavity)) {}

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  const SimplifyMesh& mesh() const { return m_; }

  /// Runs opt.threads workers until the time, the target or the cavities
  /// run out; `on_progress` is called from this thread.
  void run(const SimplifyProgress& on_progress) {
    std::vector<std::thread> workers;
    std::atomic<int> running{std::max(1, opt_.threads)};
    for (int t = 0; t < std::max(1, opt_.threads); ++t)
      workers.emplace_back([&] {
        try {
          work();
        } catch (...) {  // ends every worker; rethrown below, in the caller's thread
          std::lock_guard<std::mutex> lock(mu_);
          if (!error_) error_ = std::current_exception();
        }
        --running;
      });
    double last = 0;
    while (running.load() > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (!on_progress || opt_.progress_every_s <= 0 || seconds() - last < opt_.progress_every_s) continue;
      last = seconds();
      std::lock_guard<std::mutex> lock(mu_);
      st_.hexes_after = static_cast<int>(m_.hexes.size());
      st_.time_s = last;
      on_progress(st_);
    }
    for (std::thread& w : workers) w.join();
    if (error_) std::rethrow_exception(error_);
  }

  /// The cavity of opt.cavity, tried once.
  void try_given() {
    Candidate c;
    c.hexes = opt_.cavity;
    ++st_.cavities;
    st_.largest_cavity = static_cast<int>(c.hexes.size());
    if (std::optional<Job> job = prepare(c)) finish(*job, search(*job));
  }

 private:
  bool go_on() const {
    return !saturated_ && !error_ && static_cast<int>(m_.hexes.size()) > std::max(1, opt_.stop_at) &&
           seconds() < opt_.time_limit_s && !(opt_.interrupt && opt_.interrupt->load());
  }

  void work() {
    for (;;) {
      std::optional<Job> job;
      {
        std::lock_guard<std::mutex> lock(mu_);
        if (!go_on()) return;
        const Candidate c = select();
        ++st_.cavities;
        st_.largest_cavity = std::max(st_.largest_cavity, static_cast<int>(c.hexes.size()));
        job = prepare(c);
        if (!job) failed();
      }
      if (!job) continue;
      const RemeshResult r = search(*job);
      std::lock_guard<std::mutex> lock(mu_);
      if (finish(*job, r)) succeeded();
      else failed();
    }
  }

  /// After an improvement: back to the smallest cavities.
  void succeeded() {
    size_ = std::max(2, opt_.min_cavity);
    fails_ = 0;
    tried_.clear();
    new_in_cycle_ = 1;
  }

  /// After a cavity that did not improve: the next size once enough failed.
  void failed() {
    if (++fails_ < attempts()) return;
    fails_ = 0;
    if (size_ < opt_.max_cavity) {
      ++size_;
      return;
    }
    // A whole cycle of sizes without a cavity not tried before: nothing is left to try.
    saturated_ = new_in_cycle_ == 0;
    new_in_cycle_ = 0;
    size_ = std::max(2, opt_.min_cavity);
  }

  int attempts() const {
    if (opt_.attempts_per_size > 0) return opt_.attempts_per_size;
    return std::max(10, 2 * static_cast<int>(m_.hexes.size()) / size_);
  }

  int random(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  /// A cavity of about size_ hexahedra: half of them grown from a random
  /// hexahedron, a quarter from a vertex's star, a quarter from an edge's;
  /// half of them grown compact.
  Candidate select() {
    const int kind = random(4);
    const int nb = b_.num_vertices(), nv = m_.num_vertices;
    Candidate c;
    if (kind == 2 && nv > nb) {
      c.seed = CavitySeed::Vertex;
      c.hexes = vertex_star(index_, nb + random(nv - nb));
    } else if (kind == 3) {
      const Hex& h = m_.hexes[random(static_cast<int>(m_.hexes.size()))];
      const auto& e = cube::edges[random(12)];
      c.seed = CavitySeed::Edge;
      c.hexes = edge_star(m_.hexes, index_, h[e[0]], h[e[1]]);
    }
    if (c.hexes.empty() || static_cast<int>(c.hexes.size()) > opt_.max_cavity) {
      c.seed = CavitySeed::Hexahedron;
      c.hexes = {random(static_cast<int>(m_.hexes.size()))};
    }
    c.compact = random(2) == 0;
    c.hexes = grow_cavity(m_.hexes, index_, c.hexes, size_, rng_, c.compact);
    return c;
  }

  /// The cavity's sphere and context, if it is worth a search: not tried
  /// since the last change, bounded by one sphere, with interior vertices.
  std::optional<Job> prepare(const Candidate& c) {
    std::vector<int> key = c.hexes;
    std::sort(key.begin(), key.end());
    if (!tried_.insert(key).second) {
      ++st_.repeated;
      return std::nullopt;
    }
    ++new_in_cycle_;
    CavitySurface s = cavity_surface(m_.hexes, c.hexes);
    if (c.hexes.size() < 2 || s.interior < std::max(1, opt_.min_interior)) return std::nullopt;
    std::optional<QuadMesh> sphere = surface_sphere(s);
    if (!sphere) return std::nullopt;
    ++st_.spheres;
    Problem::OutsidePairs context = cavity_context(m_.hexes, index_, c.hexes, s);
    return Job{c, std::move(s), std::move(*sphere), std::move(context), version_};
  }

  /// The search of a job's cavity (no lock held: it reads the job only).
  RemeshResult search(const Job& job) const {
    RemeshOptions ro;
    ro.time_limit_s = opt_.cavity.empty() ? std::min(opt_.cavity_time_s, std::max(0.0, opt_.time_limit_s - seconds()))
                                          : opt_.cavity_time_s;
    ro.vertex_slack = opt_.vertex_slack;
    ro.parity_change = opt_.parity_change;
    ro.context = opt_.context;
    ro.table = opt_.table;
    ro.shelling_time_s = opt_.shelling_time_s;
    ro.interrupt = opt_.interrupt;
    return remesh_cavity(job.sphere, job.context, static_cast<int>(job.c.hexes.size()), job.s.interior, ro);
  }

  /// The search's figures counted, and its mesh put in place if it found one
  /// and the mesh is still the one the job was taken from.
  bool finish(const Job& job, const RemeshResult& r) {
    st_.nodes += r.nodes;
    st_.search_s += r.time_s;
    st_.not_balls += r.not_balls;
    if (!r.found) {
      ++(r.exhausted ? st_.exhausted : st_.timed_out);
      return false;
    }
    if (job.version != version_) {
      ++st_.stale;
      return false;
    }
    return replace(job.c, job.s, r);
  }

  /// Puts the remeshing in place (with Keep: if it can be untangled).
  bool replace(const Candidate& c, const CavitySurface& s, const RemeshResult& r) {
    SimplifyMesh next;
    std::vector<int> old;
    next.hexes = replace_cavity(m_.hexes, c.hexes, s, r.hexes, b_.num_vertices(), &next.num_vertices, &old);
    if (!check_hex_mesh(b_, next.hexes, next.num_vertices, 1).valid) {
      ++st_.context_failures;  // with the context on, impossible (a bug)
      return false;
    }
    SimplifyStep step{static_cast<int>(m_.hexes.size()), m_.num_vertices, static_cast<int>(c.hexes.size()),
                      static_cast<int>(s.global.size()) + s.interior, static_cast<int>(s.quads.size()),
                      static_cast<int>(r.hexes.size()), static_cast<int>(s.global.size()) + r.interior,
                      seed_name(c.seed), r.by_shelling ? "shelling" : "search", r.nodes, r.time_s, 0, 0, -2};
    if (opt_.geometry == SimplifyGeometry::Keep) {
      StepGeometryOptions go;
      go.time_limit_s = opt_.step_geometry_s;
      StepGeometry g = place_after_step(m_.points, next.hexes, next.num_vertices, b_.num_vertices(), old,
                                        s.global, go);
      step.geometry_s = g.time_s;
      if (!g.valid || g.quality.min < opt_.min_quality) {
        ++st_.undone;
        return false;
      }
      step.min_quality = g.quality.min;
      next.points = std::move(g.points);
    } else {
      next.points = carry_points(m_.points, next.hexes, next.num_vertices, old);
    }
    m_ = std::move(next);
    index_ = MeshIndex(m_.hexes, m_.num_vertices);
    ++version_;
    ++st_.replaced;
    if (r.by_shelling) ++st_.by_shelling;
    step.at_s = seconds();
    st_.steps.push_back(step);
    if (on_better_) on_better_(m_, step);
    return true;
  }

  const QuadMesh& b_;
  SimplifyMesh m_;
  const SimplifyOptions& opt_;
  SimplifyStats& st_;
  const SimplifyCallback& on_better_;
  std::mt19937_64 rng_;
  MeshIndex index_;
  int size_;
  int fails_ = 0;
  int new_in_cycle_ = 0;
  bool saturated_ = false;
  std::set<std::vector<int>> tried_;  ///< since the last change
  std::uint64_t version_ = 0;          ///< replacements so far
  std::mutex mu_;                      ///< the mesh, the schedule, the statistics
  std::exception_ptr error_;           ///< a worker's exception: every worker stops
  Clock::time_point start_ = Clock::now();
};

/// With Untangle: the result untangled once, from its points.
void untangle_result(const QuadMesh& boundary, SimplifyMesh* m, const SimplifyOptions& opt, SimplifyStats* st) {
  UntangleOptions uo;
  uo.time_limit_s = opt.final_untangle_s;
  const UntangleResult u = untangle(boundary.points(), m->hexes, m->num_vertices, uo, &m->points);
  st->geometry_valid = u.success;
  if (u.success) m->points = u.points;
}

}  // namespace

SimplifyMesh simplify_mesh(const QuadMesh& boundary, SimplifyMesh mesh, const SimplifyOptions& options,
                           SimplifyStats* stats, const SimplifyCallback& on_better,
                           const SimplifyProgress& on_progress) {
  SimplifyOptions opt = options;
  opt.max_cavity = std::max(2, opt.max_cavity);
  opt.min_cavity = std::clamp(opt.min_cavity, 2, opt.max_cavity);
  SimplifyStats st;
  st.hexes_before = static_cast<int>(mesh.hexes.size());
  if (mesh.points.size() < static_cast<std::size_t>(mesh.num_vertices))
    mesh.points.resize(mesh.num_vertices);
  for (int v = 0; v < boundary.num_vertices(); ++v) mesh.points[v] = boundary.points()[v];
  Simplifier s(boundary, std::move(mesh), opt, &st, on_better);
  if (!opt.cavity.empty()) s.try_given();
  else s.run(on_progress);
  SimplifyMesh out = s.mesh();
  if (opt.geometry == SimplifyGeometry::Untangle) untangle_result(boundary, &out, opt, &st);
  if (opt.geometry != SimplifyGeometry::None) {
    st.quality = mesh_quality(out.points, out.hexes);
    if (opt.geometry == SimplifyGeometry::Keep) st.geometry_valid = st.quality.valid();
  }
  st.hexes_after = static_cast<int>(out.hexes.size());
  st.vertices_after = out.num_vertices;
  st.interrupted = opt.interrupt && opt.interrupt->load();
  st.time_s = s.seconds();
  if (stats) *stats = st;
  return out;
}

}  // namespace hexcp
