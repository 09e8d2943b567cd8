#pragma once
// What a call refuses with: the message of the std::invalid_argument it throws, or "" when it
// returns (so that a test compares one string, and a missing refusal fails as a wrong message).
#include <stdexcept>
#include <string>

namespace basinmesh::test {

template <class Call>
std::string refusal_of(Call&& call) {
  try {
    (void)call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace basinmesh::test
