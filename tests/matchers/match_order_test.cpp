// Which fault matchers.nearest matches when and where, on hand-made fault paths: faults that end on
// others after them (a ring refused), and placement shared's reference horizon per fault.
#include "match_order.hpp"
#include "matched_nodes.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace basinmesh::matching {
namespace {

BasinModel faults(std::initializer_list<const char*> names) {
  BasinModel model;
  for (const char* n : names) {
    Surface s;
    s.name = n;
    model.faults.push_back(std::move(s));
  }
  return model;
}

FaultPath path(std::int32_t fault, double length, std::int32_t ends_on = BorderTag::kNone,
               std::int32_t starts_on = BorderTag::kNone, bool ends_inside = false) {
  FaultPath p;
  p.fault = fault;
  p.path.points = {{0, 0}, {length, 0}};
  p.ends_on = ends_on;
  p.starts_on = starts_on;
  p.ends_inside = ends_inside;
  return p;
}

std::vector<std::int32_t> order_of(const std::vector<const FaultPath*>& order) {
  std::vector<std::int32_t> out;
  for (const auto* p : order) out.push_back(p->fault);
  return out;
}

TEST(MatchOrder, FaultsThatEndOnOthersComeAfterThem) {
  const BasinModel model = faults({"f1", "f2", "f3"});
  // f3 ends on f2, which ends on f1; f1 is cut in two paths by f2 (both must be matched first).
  const std::vector<FaultPath> paths{path(2, 1, 1), path(1, 1, 0), path(0, 1), path(0, 2)};
  EXPECT_EQ(order_of(junction_order(paths, model, "horizon H")), (std::vector<std::int32_t>{0, 0, 1, 2}));
  // A fault between two others: after both.
  const std::vector<FaultPath> between{path(2, 1, 0, 1), path(1, 1), path(0, 1)};
  EXPECT_EQ(order_of(junction_order(between, model, "horizon H")), (std::vector<std::int32_t>{1, 0, 2}));
}

TEST(MatchOrder, ARingOfJunctionsIsRefused) {
  const BasinModel model = faults({"f1", "f2"});
  const std::vector<FaultPath> ring{path(0, 1, 1), path(1, 1, 0)};
  try {
    junction_order(ring, model, "horizon H");
    FAIL() << "a ring of junctions accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "horizon H: fault f1 ends on faults that end on it in turn (a ring of junctions): not supported yet");
  }
}

TEST(MatchOrder, SharedReferenceIsTheMiddleHorizonOrTheLongestReach) {
  const BasinModel model = faults({"across", "tip", "junction"});
  UnfoldedModel unfolded;
  unfolded.horizons.resize(5);
  // "across" cuts horizons 0..3 (the middle of five is 2); "tip" ends inside and reaches furthest on
  // horizon 1; "junction" ends on "across" and is matched on its horizon, after it.
  for (std::size_t h = 0; h < 4; ++h) unfolded.horizons[h].fault_paths.push_back(path(0, 10));
  for (std::size_t h = 0; h < 3; ++h)
    unfolded.horizons[h].fault_paths.push_back(path(1, h == 1 ? 7.0 : 3.0, BorderTag::kNone, BorderTag::kNone, true));
  unfolded.horizons[4].fault_paths.push_back(path(2, 5, 0));
  const auto references = shared_references(unfolded, model);
  EXPECT_EQ(references.horizon.at(0), 2U);
  EXPECT_EQ(references.horizon.at(1), 1U);
  EXPECT_EQ(references.horizon.at(2), 2U);
  EXPECT_EQ(references.order, (std::vector<std::int32_t>{0, 1, 2}));
  EXPECT_EQ(references.ends_on.at(2), 0);
}

TEST(MatchOrder, SharedRefusesAJunctionOnAJunction) {
  const BasinModel model = faults({"f1", "f2", "f3"});
  UnfoldedModel unfolded;
  unfolded.horizons.resize(1);
  unfolded.horizons[0].fault_paths = {path(0, 1), path(1, 1, 0), path(2, 1, 1)};
  try {
    shared_references(unfolded, model);
    FAIL() << "accepted";
  } catch (const SharedChainsFold& e) {
    EXPECT_STREQ(e.what(),
                 "fault f3 ends on fault f2, which ends on another fault too: placement shared does not place such "
                 "faults yet (placement per_horizon does)");
  }
}

TEST(MatchOrder, PathLength) {
  Polyline2 p;
  p.points = {{0, 0}, {3, 4}, {3, 10}};
  EXPECT_DOUBLE_EQ(path_length(p), 11.0);
}

}  // namespace
}  // namespace basinmesh::matching
