// hexcp — propagators: FaceMatch.
#include "propagators/face_match.hpp"

#include "mesh/hex_pattern.hpp"

#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::prop {

QuadTable boundary_quad_table(Space& home, const Problem& pb, int slots) {
  const int cap = pb.num_boundary_quads() + 6 * slots;
  QuadTable t(raw_alloc<QuadTable::Record>(home, cap), raw_alloc<int>(home, pb.labels()), cap, pb.labels());
  for (const Quad& q : pb.boundary().quads()) t.add(q);
  return t;
}

QuadTable copy_quad_table(Space& home, const QuadTable& t, int labels, int slots_left) {
  const int cap = t.size() + 6 * slots_left;
  QuadTable c;
  c.copy_from(t, raw_alloc<QuadTable::Record>(home, cap), raw_alloc<int>(home, labels), cap);
  return c;
}

bool add_hex_faces(QuadTable& t, const Hex& h) {
  for (const auto& f : cube::faces) {
    int q = t.with_diagonal(h[f[0]], h[f[2]]);
    if (q >= 0) {
      if (!t.is_open(q)) return false;
      t.close(q);
    } else {
      t.add({h[f[0]], h[f[3]], h[f[2]], h[f[1]]});
    }
  }
  return true;
}

FaceMatch::FaceMatch(Home home, const IntVarArgs& x, const Problem& pb)
    : SlotPropagator(home, x, pb, Int::PC_INT_DOM),
      quads_(boundary_quad_table(home, pb, x.size() / 8)) {}

FaceMatch::FaceMatch(Space& home, FaceMatch& p)
    : SlotPropagator(home, p), quads_(copy_quad_table(home, p.quads_, p.pb_->labels(), p.slots_ - p.cur_)) {}

ExecStatus FaceMatch::post(Home home, const IntVarArgs& x, const Problem& pb) {
  (void)new (home) FaceMatch(home, x, pb);
  return ES_OK;
}

Propagator* FaceMatch::copy(Space& home) { return new (home) FaceMatch(home, *this); }

std::size_t FaceMatch::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

ExecStatus FaceMatch::filter(Space& home, Int::IntView* v) {
  // Case B reads domains, so any change may change the result: run again.
  bool changed = false;
  auto note = [&](ModEvent me) {
    if (me != ME_GEN_NONE) changed = true;
    return !me_failed(me);
  };
  for (const auto& f : cube::faces) {
    // The directed diagonal (u, w) of the face cycle (u, s1, w, s3).
    for (int d = 0; d < 4; ++d) {
      const int u = f[d], s1 = f[(d + 1) & 3], w = f[(d + 2) & 3], s3 = f[(d + 3) & 3];
      if (!v[u].assigned()) continue;
      const int a = v[u].val();
      if (v[w].assigned()) {
        if (d >= 2) continue;  // the same diagonal, seen from w
        int rot;
        const int q = quads_.with_diagonal(a, v[w].val(), &rot);
        if (q >= 0) {
          // The face is quad q: it must be open, with q's other vertices.
          if (!quads_.is_open(q)) return ES_FAILED;
          const int* c = quads_.cycle(q);
          if (!note(v[s1].eq(home, c[(rot + 1) & 3]))) return ES_FAILED;
          if (!note(v[s3].eq(home, c[(rot + 3) & 3]))) return ES_FAILED;
        } else {
          // A new face: its other diagonal is no quad diagonal.
          for (int side = 0; side < 2; ++side) {
            const int b = side ? s3 : s1, t = side ? s1 : s3;
            if (!v[b].assigned()) continue;
            if (v[t].assigned()) {
              if (quads_.with_diagonal(v[b].val(), v[t].val()) >= 0) return ES_FAILED;
              continue;
            }
            bool ok = true;
            quads_.for_each_around(v[b].val(), [&](int q2, int i) {
              if (ok) ok = note(v[t].nq(home, quads_.cycle(q2)[(i + 2) & 3]));
            });
            if (!ok) return ES_FAILED;
          }
        }
      } else {
        // w may be a quad diagonal partner c of a only if that quad is open
        // and the face's other vertices can still be the quad's.
        bool ok = true;
        quads_.for_each_around(a, [&](int q, int i) {
          if (!ok) return;
          const int* c = quads_.cycle(q);
          const int partner = c[(i + 2) & 3];
          if (!v[w].in(partner)) return;
          if (quads_.is_open(q) && v[s1].in(c[(i + 1) & 3]) && v[s3].in(c[(i + 3) & 3])) return;
          ok = note(v[w].nq(home, partner));
        });
        if (!ok) return ES_FAILED;
      }
    }
  }
  return changed ? ES_NOFIX : ES_FIX;
}

ExecStatus FaceMatch::commit_hex(Space&, const Hex& h) {
  return add_hex_faces(quads_, h) ? ES_OK : ES_FAILED;
}

void face_match(Home home, const IntVarArgs& x, const Problem& pb) {
  if (home.failed()) return;
  GECODE_ES_FAIL(FaceMatch::post(home, x, pb));
}

}  // namespace hexcp::prop
