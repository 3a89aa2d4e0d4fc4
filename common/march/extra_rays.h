// The rays a pixel traces beyond its one primary ray, for the scenes that ask for them
// (docs/design.md "Secondary rays and supersampling"): n x n samples per pixel, and reflected
// and refracted rays up to max_bounces deep. A plain struct of fixed size, like SceneData, and
// apart from it: a program for a scene that asks for none of this has no trace of it, not even
// in its data (common/codegen/program.h).
#pragma once

#include "common/march/scene_data.h"

namespace isotrace::core {

// Caps of the scene keys (checked where a scene is read): image.samples is n^2 with n at most
// kMaxSamplesPerSide, shading.max_bounces at most kMaxBounces. The bounce stack of a program
// holds max_bounces + 1 rays.
constexpr int kMaxSamplesPerSide = 8;
constexpr int kMaxBounces = 8;

// How a surface passes light on, from Material: weights in [0, 1] and the index of refraction
// of its inside (where f < 0: the gradient points out of it).
template <class R>
struct OpticsData {
  R reflect;  // mirror weight
  R refract;  // transmission weight
  R ior;      // index of refraction inside the surface; outside is 1
};

template <class R>
struct ExtraRaysData {
  int samples_per_side;  // n: n x n samples per pixel; 1 is the pixel's centre alone
  int max_bounces;       // reflected or refracted rays after the primary one, along any path
  R bias;                // a secondary ray starts bias * max(1, t) off the surface it leaves
  OpticsData<R> optics[kMaxSurfaces];
};

}  // namespace isotrace::core
