#pragma once
// Defaults that several components share, each written once: the options that take one of them
// use the constant, so a change of the paper's setting is one line.
namespace scx::core {

inline constexpr double kVoxelSize = 0.08;        // [m] of the measured and SC layers (and the SC volume)
inline constexpr double kSensorRange = 5.0;       // [m] the depth camera's, and the integrators' ray length
inline constexpr double kCollisionRadius = 0.35;  // [m] the robot's sphere

}  // namespace scx::core
