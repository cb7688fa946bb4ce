// hexcp — branchers: which free vertex of the hexahedron under construction
// is branched on next, and in which order its candidate labels are tried.
//
// Both are pure search strategies: any choice is complete (every candidate
// is tried), so they change the tree's shape, not its solutions. Adding
// one: a class in vertex_order.cpp and one line in its registry.
#pragma once

#include <string>
#include <vector>

#include <gecode/int.hh>

namespace hexcp::branch {

class VertexOrder {
 public:
  virtual ~VertexOrder() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// A position 0..7 whose view is unassigned (there is one).
  virtual int select(const Gecode::Int::IntView* v) const = 0;
};

class ValueOrder {
 public:
  virtual ~ValueOrder() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// Reorders the candidate labels (given in increasing order).
  virtual void order(std::vector<int>& labels) const = 0;
};

/// Every registered strategy, the default first.
const std::vector<const VertexOrder*>& vertex_orders();
const std::vector<const ValueOrder*>& value_orders();
/// The strategy called `name` ("" = the default), or null.
const VertexOrder* find_vertex_order(const std::string& name);
const ValueOrder* find_value_order(const std::string& name);

}  // namespace hexcp::branch
