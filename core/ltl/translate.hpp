#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "core/ltl/formula.hpp"
#include "core/ltl/syntax.hpp"

namespace lockstep::core::ltl {

/// Looks up the names used inside atoms. Either function returns nullopt for an unknown name.
struct NameResolver {
  std::function<std::optional<RegionId>(std::string_view)> region;
  std::function<std::optional<ObjectId>(std::string_view)> object;
};

/// Result of compiling a specification: a normal-form formula, or errors with offsets into the
/// specification text.
struct CompileResult {
  FormulaId formula;
  std::vector<LtlError> errors;
  [[nodiscard]] bool ok() const { return errors.empty(); }
};

/// Limits that keep adversarial specifications from exhausting the stack.
inline constexpr std::size_t kMaxSpecLength = 64 * 1024;
inline constexpr std::size_t kMaxSpecNodes = 4096;

/// Which specifications translate accepts.
struct CompileOptions {
  /// False: only syntactically co-safe specs (the thesis' problem). True: full LTL without
  /// next (`G`, `R`, `W`, negated `U` and `F` become releases); `X` is rejected either way.
  bool fullLtl = false;
};

/// Pushes negations inward (NNF), rejects what is not allowed (unless `options.fullLtl`: what
/// is not syntactically co-safe, `G`, `[]`, `R`, `W`, a negated `U` or `F`; always `X`) with the
/// operator's position, resolves names, and builds the hash-consed normal form in `store`.
CompileResult translate(const SyntaxTree& tree, FormulaStore& store, const NameResolver& names,
                        CompileOptions options = {});

/// parseLtl + translate.
CompileResult compileSpec(std::string_view text, FormulaStore& store, const NameResolver& names,
                          CompileOptions options = {});

}  // namespace lockstep::core::ltl
