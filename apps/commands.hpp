#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "apps/exit_code.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/diagnostic.hpp"

namespace lockstep::apps {

/// `lockstep plan SCENARIO [--planner NAME] [--json] ...`.
ExitCode runPlan(const std::vector<std::string>& args);
/// `lockstep map info FILE` and `lockstep map show FILE --out PNG`.
ExitCode runMap(const std::vector<std::string>& args);
/// `lockstep generate --map FILE --robots N --objects K [--mix] --seed S [--out FILE]`.
ExitCode runGenerate(const std::vector<std::string>& args);
/// `lockstep import-kiva MAP TASKS [--tasks K] [--out FILE]`.
ExitCode runImportKiva(const std::vector<std::string>& args);
/// `lockstep render SCENARIO --out DIR [--video FILE.mp4] [--figures] ...`.
ExitCode runRender(const std::vector<std::string>& args);
/// `lockstep simulate SCENARIO --out DIR [--planner ...]`.
ExitCode runSimulate(const std::vector<std::string>& args);
/// `lockstep check PATH... [--junit FILE] [--update] [-j N]`: regression scenarios.
ExitCode runCheck(const std::vector<std::string>& args);

/// The help of `plan` (its planner lines come from the planner registry). Static lifetime.
const std::string& planHelp();
/// The help of `simulate` (with the bus options). Static lifetime.
const std::string& simulateHelp();
extern const char* const kMapHelp;
extern const char* const kGenerateHelp;
extern const char* const kImportKivaHelp;
extern const char* const kRenderHelp;
extern const char* const kSimulateHelp;
extern const char* const kCheckHelp;

/// Prints the diagnostic of a bad file (one line FILE:LINE:COLUMN: error: ...); returns BadInput.
ExitCode loadFailure(const maps::LoadError& error);

/// Opens `path` for the agents' message trace (one JSON object per line) and points
/// `options.trace` at it; `file` must outlive the run. False when it cannot be written.
bool openTrace(const std::string& path, std::ofstream& file,
               core::coord::DecentralizedOptions& options);

}  // namespace lockstep::apps
