#pragma once

#include <optional>

#include "core/fitting/correspondence_matcher.h"

namespace fitgrasp {

/// Past the paper: how far a two-finger grasp squeezes off its contact surfaces. Each finger
/// pushes along the line between the two fingers' mean contact points (toward the other finger
/// for an external grip, `release_sign` +1; away from it for an internal one, −1). Returns the
/// larger, over the two fingers, of the angle between that push and the finger's mean inward
/// surface normal (−n_q), radians, or nullopt when a finger has no pair. Two flat patches hold
/// by friction μ only while it is at most atan(μ): pads closing on a round part below its
/// equator push it up and out of the jaw, however well their RMS and coverage look.
std::optional<double> SqueezeAngle(const Correspondences& pairs, double release_sign);

}  // namespace fitgrasp
