#pragma once

#include "results/database.h"

// The batch's names for the results database (src/results/database.h).

namespace scout::eval {

/// One row of `runs`: a test's record (core/sim/run_record.h).
using RunRow = RunRecord;
using results::DbError;
using results::kIdentityKeys;
using results::merge_databases;
using results::Meta;
using results::meta_mismatch;
using results::ResultsDb;
using results::Statement;

}  // namespace scout::eval
