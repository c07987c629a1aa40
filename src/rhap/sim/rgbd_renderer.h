#pragma once
// Synthetic RGB-D frames of a RenderWorld with walking people, by ray casting one ray per pixel
// centre (u + 0.5, v + 0.5) against analytic solids. In the optical frame the ray of pixel (u, v)
// is t·d with d = ((u + 0.5 − cx)/fx, (v + 0.5 − cy)/fy, 1), so the hit parameter t is the depth
// z itself (not the ray length). Solids are culled per 16×16 tile by their projected bounding
// boxes (near-plane clipped) and tested in order of their nearest depth, stopping once the best
// hit is nearer than the next solid can be.
// RGB: albedo·pattern·(ambient + key·max(0, n·l) + fill·(n·v)) + noise, v towards the camera
// (noise: triangular, σ = noise_sigma); materials with wrap w > 0 use max(0, (n·l + w)/(1 + w))
// (soft light); on people (label ≠ 0) the ambient term is hemispherical, ·(0.8 + 0.2·n_z), and
// occluded near the floor, ·(1 − 0.45·exp(−12·z/m)); patterns: floor tiles, cloth (value noise in
// map coordinates, Material::kCloth). Silhouette pixels (a 4-neighbour hits another solid) get
// the mean of 4 sub-pixel rays when antialiasing.
// Depth noise, Kinect v1 / Xtion-like (Nguyen, Izadi & Lovell 2012, "Modeling Kinect sensor
// noise for improved 3D reconstruction and tracking"): z̃ = z + σ_z·n, n ~ N(0, 1) drawn as
// Irwin–Hall (12 uniforms − 6), with
//   σ_z(z, θ) = a + b·(z − z₀)² + c·θ² / (√z·(π/2 − θ)²),  a = 1.2 mm, b = 1.9 mm/m², z₀ = 0.4 m,
//   c = 0.1 mm·√m (θ: angle between ray and surface normal; σ(2 m) ≈ 6.1 mm, σ(4 m) ≈ 25.8 mm);
// then optionally disparity quantisation d = f_d·B/z rounded to 1/8 px (f_d = 580 px,
// B = 7.5 cm: Δz ≈ 2.9 mm·z²/m²); NaN outside [min_range, max_range], beyond the incidence
// limit, at depth edges (a 4-neighbour differs by > edge_jump_m or has no return) with a
// probability, and at random.
// Noise is a hash of (seed, pixel, channel): identical for a seed, independent of thread count;
// callers vary the seed per frame.
#include <cstdint>
#include <string>
#include <vector>

#include "rhap/perception/rgbd_frame.h"
#include "rhap/sim/person_body.h"
#include "rhap/sim/render_world.h"

namespace rhap::sim {

struct DepthNoiseParams {
  bool enabled = true;  // false: the exact z of the first hit at any range (NaN only on no hit)
  double sigma_base_m = 0.0012;           // a
  double sigma_quadratic_per_m = 0.0019;  // b (metres of σ per m² of (z − z₀)²)
  double sigma_offset_m = 0.4;            // z₀
  double sigma_angle_m = 0.0001;          // c (grazing term; 0 disables)
  bool quantise = true;                   // disparity quantisation
  double disparity_focal_px = 580.0;      // f_d of the IR camera
  double disparity_baseline_m = 0.075;    // B, projector–camera baseline
  double disparity_step_px = 0.125;       // quantisation step of the disparity
  double min_range_m = 0.5;               // closer returns are NaN
  double max_range_m = 8.0;               // farther returns are NaN
  double max_incidence_rad = 1.4835;      // 85°: steeper grazing angles give no return
  double edge_jump_m = 0.1;               // a 4-neighbour this much nearer/farther marks an edge
  double edge_dropout_probability = 0.5;  // edge pixels without a return
  double random_dropout_probability = 0.002;  // any pixel without a return

  template <class V>
  void visit(V& v) {
    v.field("enabled", enabled, "false: the exact z of the first hit at any range");
    v.field("sigma_base_m", sigma_base_m, "a");
    v.field("sigma_quadratic_per_m", sigma_quadratic_per_m, "b (m of σ per m² of (z − z₀)²)");
    v.field("sigma_offset_m", sigma_offset_m, "z₀");
    v.field("sigma_angle_m", sigma_angle_m, "c (grazing term; 0 disables)");
    v.field("quantise", quantise, "disparity quantisation");
    v.field("disparity_focal_px", disparity_focal_px, "f_d of the IR camera");
    v.field("disparity_baseline_m", disparity_baseline_m, "B, projector–camera baseline");
    v.field("disparity_step_px", disparity_step_px, "quantisation step of the disparity");
    v.field("min_range_m", min_range_m, "closer returns are NaN");
    v.field("max_range_m", max_range_m, "farther returns are NaN");
    v.field("max_incidence_rad", max_incidence_rad, "steeper grazing angles give no return");
    v.field("edge_jump_m", edge_jump_m, "a 4-neighbour this much nearer/farther marks an edge");
    v.field("edge_dropout_probability", edge_dropout_probability, "edge pixels without a return");
    v.field("random_dropout_probability", random_dropout_probability, "any pixel without a return");
  }
  // Throws rhap::Error naming the field.
  void validate() const;
};

struct RgbParams {
  Vec3 key_light_direction = Vec3(0.35, 0.25, 1.0);  // towards the light, in map (normalised)
  double key_intensity = 0.45;                       // Lambertian key light
  double fill_intensity = 0.35;               // Lambertian fill light at the camera (n·view)
  double ambient = 0.3;                       // uniform ambient term
  Colour background = rgb255(205, 205, 210);  // pixels that hit nothing (a bright ceiling)
  double noise_sigma = 2.0;  // per-channel noise σ (triangular), in 0–255 levels (0 = none)
  bool antialias = true;     // 4 sub-pixel rays on silhouette pixels (RGB only)

  // The key light direction (Vec3) and the background (Colour) are left out: the visitor has no
  // vector or colour kind.
  template <class V>
  void visit(V& v) {
    v.field("key_intensity", key_intensity, "Lambertian key light");
    v.field("fill_intensity", fill_intensity, "Lambertian fill light at the camera");
    v.field("ambient", ambient, "uniform ambient term");
    v.field("noise_sigma", noise_sigma, "per-channel noise σ in 0–255 levels (0 = none)");
    v.field("antialias", antialias, "4 sub-pixel rays on silhouette pixels");
  }
  void validate() const;
};

struct RenderParams {
  DepthNoiseParams depth;
  RgbParams rgb;
  BodyParams body;
  double near_m = 0.02;  // hits nearer than this along the optical axis are ignored
  int tile_px = 16;      // culling tile size
  // No depth noise, no dropouts, no range limits, no RGB noise, no antialiasing: exact images.
  static RenderParams exact();

  template <class V>
  void visit(V& v) {
    v.group("depth", depth, "depth noise (Kinect v1 / Xtion-like)");
    v.group("rgb", rgb, "shading and colour noise");
    v.group("body", body, "the people's bodies and gait");
    v.field("near_m", near_m, "hits nearer than this along the optical axis are ignored");
    v.field("tile_px", tile_px, "culling tile size");
  }
  void validate() const;
};

// One frame: rgb, depth_m (noisy per params.depth), truth_instances (person id + 1 where a person
// is the first hit, whatever the depth noise), both stamps = stamp_s, intrinsics and map_T_camera.
// Throws rhap::Error for invalid intrinsics or params, a non-finite stamp, a map_T_camera that is
// not a finite rigid transform, a bad solid or a bad person (person_body's checks).
perception::RgbdFrame render(const RenderWorld& world, const std::vector<RenderPerson>& people,
                             const perception::PinholeIntrinsics& intrinsics,
                             const perception::Isometry3& map_T_camera, double stamp_s,
                             const RenderParams& params = {}, uint64_t seed = 0);

}  // namespace rhap::sim
