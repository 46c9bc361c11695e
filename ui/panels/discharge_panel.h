#pragma once
// The discharge controls (MODEL.md sections 2-3) and the solver's report next to them: which
// strands sub-stepped, saturated or were unstable, the solve time, and the estimated error of the
// chosen integrator against a converged solve.
#include "editor/editor_context.h"

namespace glow::ui {

// The scene-wide section; true when edited.
bool drawDischargeSection(EditorContext& ctx, Scene& working);
// A mesh's or strand's override: a checkbox per key to override it, then the key's widget.
bool drawDischargeOverride(EditorContext& ctx, const Scene& working, DischargeOverride& override);
void drawDiagnostics(EditorContext& ctx);

}  // namespace glow::ui
