#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lockstep::apps {

/// `lockstep map info FILE` and `lockstep map show FILE --out PNG`.
int runMap(const std::vector<std::string>& args);
/// `lockstep generate --map FILE --robots N --objects K [--mix] --seed S [--out FILE]`.
int runGenerate(const std::vector<std::string>& args);
/// `lockstep import-kiva MAP TASKS [--tasks K] [--out FILE]`.
int runImportKiva(const std::vector<std::string>& args);
/// `lockstep render SCENARIO --out DIR [--video FILE.mp4] [--figures] ...`.
int runRender(const std::vector<std::string>& args);
/// `lockstep simulate SCENARIO --out DIR [--planner ...]`.
int runSimulate(const std::vector<std::string>& args);

extern const char* const kMapHelp;
extern const char* const kGenerateHelp;
extern const char* const kImportKivaHelp;
extern const char* const kRenderHelp;
extern const char* const kSimulateHelp;

/// The whole of `s` as a decimal integer, or nullopt.
std::optional<long long> parseInt(std::string_view s);

/// Prints "lockstep: error: MSG" and the help text; returns exit status 2.
int usageError(const std::string& msg, const char* help);

}  // namespace lockstep::apps
