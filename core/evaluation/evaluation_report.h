#pragma once

#include <string>

#include "core/evaluation/evaluation_summary.h"

namespace fitgrasp {

/// Verdict `index` of `evaluation` as one JSON object on one line (no newline): scene, index,
/// source line, success, reason, the measured numbers and the collision hits. Lengths in m,
/// areas in m², NaN printed as null. Field list: docs/evaluation.md.
std::string VerdictJsonLine(const SceneEvaluation& evaluation, int index);

/// `{"summary": {...}}` on one line (no newline), the same figures as EvaluationSummary.
std::string SummaryJsonLine(const EvaluationSummary& summary);

/// A fixed-width table of the scene's verdicts, one row per grasp, for people.
std::string VerdictTable(const SceneEvaluation& evaluation);

/// The summary as aligned "name  value" lines, for people.
std::string SummaryTable(const EvaluationSummary& summary);

}  // namespace fitgrasp
