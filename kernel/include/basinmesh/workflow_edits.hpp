#pragma once
// Edits of a parsed workflow before it is validated, so "with and without" and
// "this value or that one" are flags, not copies of a file.
//
//   --skip smooth                 smooth's consumers read what smooth read (same data type)
//   --vary smooth.weights=a,b     smooth and everything downstream of it once per value, as
//                                 smooth@a, assemble@a, ... (written paths get .a before the extension);
//                                 a stage that reads them through a list port (compare: [quality.report])
//                                 reads every variant instead: that is where the branches meet.
#include <basinmesh/registry.hpp>
#include <basinmesh/workflow.hpp>

#include <string>

namespace basinmesh {

// Removes stage `id`; every reference to one of its outputs is replaced by the stage's input
// of the same data type. `index` numbers the --skip flag in diagnostics.
BASINMESH_API void skip_stage(Workflow& workflow, const Registry& registry, const std::string& id, int index,
                              Diagnostics& diagnostics);

// Expands workflow.variations (in order; a later one may vary a stage an earlier one cloned,
// by its new id) and clears them.
BASINMESH_API void expand_variations(Workflow& workflow, const Registry& registry, Diagnostics& diagnostics);

// The label a value gives its variant: the value's text, list items joined by 'x', anything
// but letters, digits, '_' and '-' replaced by '_' (0.5 -> 0_5, [50,50] -> 50x50).
BASINMESH_API std::string variant_label(const RawValue& value);

}  // namespace basinmesh
