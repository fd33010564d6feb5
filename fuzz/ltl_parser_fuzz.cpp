// Fuzzes the LTL parser and translation: any text must give a formula or positioned errors,
// never a crash, and error offsets must lie inside the text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/ltl/buchi.hpp"
#include "core/ltl/dfa.hpp"
#include "core/ltl/translate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lockstep::core;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ltl::FormulaStore store;
  const ltl::NameResolver names{[](std::string_view r) -> std::optional<RegionId> {
                                  if (r.size() >= 2 && r[0] == 'p')
                                    return RegionId(static_cast<unsigned>(r[1] % 8));
                                  return std::nullopt;
                                },
                                [](std::string_view o) -> std::optional<ObjectId> {
                                  if (o.size() >= 2 && o[0] == 'o')
                                    return ObjectId(static_cast<unsigned>(o[1] % 3));
                                  return std::nullopt;
                                }};
  const ltl::CompileResult r = ltl::compileSpec(text, store, names);
  for (const auto& e : r.errors)
    if (e.offset > text.size()) std::abort();
  if (r.ok() && store.atomsOf(r.formula).size() <= ltl::Dfa::kMaxAtoms) {
    ltl::Dfa dfa(store, r.formula, {64, 64, 1u << 12});
    ltl::Dfa::State q = ltl::Dfa::kInitial;
    for (std::size_t i = 0; i < size && i < 64; ++i)
      q = dfa.step(q, data[i] * 0x9e3779b97f4a7c15ull);
    (void)dfa.accepting(q);
  }
  // Full LTL: the same positioned errors; the Büchi automaton of short specs (its size is
  // exponential in the spec's, so long inputs would only measure that).
  ltl::FormulaStore full;
  const ltl::CompileResult f = ltl::compileSpec(text, full, names, {.fullLtl = true});
  for (const auto& e : f.errors)
    if (e.offset > text.size()) std::abort();
  if (f.ok() && size <= 96) {
    ltl::Buchi b(full, f.formula);
    ltl::Buchi::State q = ltl::Buchi::kInitial;
    for (std::size_t i = 0; i < size && i < 16; ++i) {
      const auto& edges = b.step(q, data[i] * 0x9e3779b97f4a7c15ull);
      if (edges.empty()) break;
      q = edges[data[i] % edges.size()].to;
    }
  }
  return 0;
}
