#pragma once

#include <string>

#include "render/gl_context.hpp"
#include "render/motion.hpp"
#include "render/render_run.hpp"
#include "render/run_notes.hpp"
#include "render/scene.hpp"

namespace lockstep::render {

/// One figure per discrete step of `motion` (step-000: the initial state) and a contact sheet,
/// in def.outDir/figures, as PNG (painted in `ctx`) or SVG. Returns the number written, or -1
/// and `why`.
int writeFigures(const core::Problem& problem, const Motion& motion, const RunNotes& notes,
                 Scene& scene, GlContext& ctx, const RenderDef& def, std::string* why);

}  // namespace lockstep::render
