#pragma once
// Which fault is matched when, and on which horizon: a fault that ends on another is matched after
// it, so that its chain of grid nodes can end on the other's; with placement shared each fault's
// chain is matched once, on one reference horizon, and every other horizon takes it from there.
#include <basinmesh/data/unfolded_model.hpp>

#include <map>
#include <string>
#include <vector>

namespace basinmesh::matching {

// One horizon's fault paths in the order they are matched: faults that end on others after every
// path of those (chains of faults ending on faults in turn). Throws std::invalid_argument, starting
// with `where`, for a ring of junctions.
std::vector<const FaultPath*> junction_order(const std::vector<FaultPath>& paths, const BasinModel& model,
                                             const std::string& where);

// Placement shared: per fault, its reference horizon (the one it cuts nearest the middle of the
// stack, or, for a fault ending inside the model, the one where its trace is longest; for a fault
// that ends on another, the other's), and the order they are matched in (faults that end on no
// other first). Throws SharedChainsFold for a fault that ends on one that ends on another.
struct SharedReferences {
  std::map<std::int32_t, std::size_t> horizon;
  std::map<std::int32_t, std::int32_t> ends_on;
  std::vector<std::int32_t> order;
};
SharedReferences shared_references(const UnfoldedModel& unfolded, const BasinModel& model);

// A polyline's length.
double path_length(const Polyline2& path);

}  // namespace basinmesh::matching
