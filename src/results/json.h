#pragma once

#include <string>

#include "core/sim/run_record.h"

namespace scout::results {

/// The one-line JSON object of a finished test (`scout run --json`, docs/evaluation.md): the
/// `json` fields of `schema` in schema order, numbers in their shortest round-trip form, NULL as
/// `null`.
std::string run_json(const RunRecord& record, const RunSchema& schema = run_schema());

}  // namespace scout::results
