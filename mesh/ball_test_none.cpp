// hexcp — mesh core: ball recognition in a build without Regina (the
// feature is off and says so).
#include "mesh/ball_test.hpp"

namespace hexcp {

bool regina_available() { return false; }

BallAnswer regina_is_ball(const std::vector<Hex>&, int, std::string* why) {
  if (why) *why = "this build has no 3-manifold recogniser (install regina-normal-dev and rebuild)";
  return BallAnswer::Unknown;
}

}  // namespace hexcp
