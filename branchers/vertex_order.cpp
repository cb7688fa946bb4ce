// hexcp — branchers: the vertex and value orders.
#include "branchers/vertex_order.hpp"

#include <algorithm>
#include <climits>

namespace hexcp::branch {

namespace {

class MinDomain : public VertexOrder {
 public:
  std::string name() const override { return "min-domain"; }
  std::string description() const override {
    return "the free vertex with the fewest candidates (ties: the first)";
  }
  int select(const Gecode::Int::IntView* v) const override {
    int pos = -1;
    unsigned best = UINT_MAX;
    for (int i = 0; i < 8; ++i)
      if (!v[i].assigned() && v[i].size() < best) {
        best = v[i].size();
        pos = i;
      }
    return pos;
  }
};

class InOrder : public VertexOrder {
 public:
  std::string name() const override { return "in-order"; }
  std::string description() const override { return "the first free vertex in VTK order"; }
  int select(const Gecode::Int::IntView* v) const override {
    for (int i = 0; i < 8; ++i)
      if (!v[i].assigned()) return i;
    return -1;
  }
};

class Increasing : public ValueOrder {
 public:
  std::string name() const override { return "increasing"; }
  std::string description() const override { return "smallest label first"; }
  void order(std::vector<int>&) const override {}
};

class Decreasing : public ValueOrder {
 public:
  std::string name() const override { return "decreasing"; }
  std::string description() const override {
    return "largest label first (the fresh interior label before existing ones)";
  }
  void order(std::vector<int>& labels) const override { std::reverse(labels.begin(), labels.end()); }
};

template <class T>
const T* find_in(const std::vector<const T*>& all, const std::string& name) {
  if (name.empty()) return all.front();
  for (auto* s : all)
    if (s->name() == name) return s;
  return nullptr;
}

}  // namespace

const std::vector<const VertexOrder*>& vertex_orders() {
  static const MinDomain min_domain;
  static const InOrder in_order;
  static const std::vector<const VertexOrder*> all{&min_domain, &in_order};
  return all;
}

const std::vector<const ValueOrder*>& value_orders() {
  static const Increasing increasing;
  static const Decreasing decreasing;
  static const std::vector<const ValueOrder*> all{&increasing, &decreasing};
  return all;
}

const VertexOrder* find_vertex_order(const std::string& name) { return find_in(vertex_orders(), name); }
const ValueOrder* find_value_order(const std::string& name) { return find_in(value_orders(), name); }

}  // namespace hexcp::branch
