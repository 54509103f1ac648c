// Pictures of a model by MuJoCo's own renderer (mjv_* scenes, mjr_* OpenGL), offscreen through
// OSMesa (Mesa's software OpenGL): no display and no GPU, and the same inputs give the same bytes.
// This header does not include <mujoco/mujoco.h>; the MuJoCo types are only declared.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "armkin/chain.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/spatial.hpp"

namespace armkin::mj {

// An 8-bit RGB picture, rows from the top: rgb has width x height x 3 bytes.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// MuJoCo's free camera (mjvCamera, type mjCAMERA_FREE): it looks at lookat from distance,
// turned by azimuth about the world z axis and tilted by elevation (negative: from above).
struct Camera {
  double azimuth_deg = 0;
  double elevation_deg = 0;
  double distance_m = 1;
  Vec3 lookat_W{};
};

using Rgba = std::array<float, 4>;

// A rod from a to b in the world (a capsule of the given radius), e.g. the gap between two tool points.
struct Segment {
  Vec3 a_W{}, b_W{};
  double radius_m = 0.002;
  Rgba rgba{1, 1, 1, 1};
};
// A sphere at a point, e.g. an IK target.
struct Marker {
  Vec3 p_W{};
  double radius_m = 0.006;
  Rgba rgba{1, 0, 0, 1};
};
// Text at a point in the scene (an mjGEOM_LABEL).
struct Label {
  Vec3 p_W{};
  std::string text;
  Rgba rgba{1, 1, 1, 1};
};

// An axis triad at a pose in the world (x red, y green, z blue), for a frame that is not in the
// model drawn, e.g. the tool frame of a second model.
struct Triad {
  Vec3 p_W{};
  Mat3 R_W{};  // its axes are the columns
  double length_m = 0.05;
};

// A second, close view pasted into the top-right corner of the picture (with a white border).
struct Inset {
  Camera camera;
  int width = 200, height = 200;  // pixels, at most the picture's size less the border
};

inline constexpr int kMinImageSide = 16;
inline constexpr int kMaxImageSide = 4096;

struct RenderConfig {
  int width = 800, height = 600;  // pixels, kMinImageSide to kMaxImageSide
  // (dof) the chain coordinates of the solid arm (rad or m), in the chain's order; every other
  // joint sits at qpos0. Each must be finite and within its joint's range.
  std::vector<double> q;
  // (dof) a second pose drawn translucent, as MuJoCo's viewer draws a reference pose: the arm's
  // geoms added again from a second mjData (mjv_addGeoms, category mjCAT_DYNAMIC), tinted and
  // made transparent.
  std::optional<std::vector<double>> ghost;
  // false: q and ghost may lie outside the joint ranges (a settled pose that contact pushed past
  // a limit); they must still be finite.
  bool within_limits = true;
  Rgba ghost_rgba{0.35f, 0.65f, 1.0f, 0.35f};  // the tint mixed in (half and half) and the alpha
  // Sites or bodies drawn as axis triads (x red, y green, z blue) at the solid pose.
  std::vector<std::string> frames;
  double triad_length_m = 0.05;
  std::vector<Triad> triads;
  std::optional<Camera> camera;  // none: default_camera
  // The floor geom (by name; "" or a name the model lacks: none) and its alpha: below 1 it is drawn
  // translucent, without its reflection, so that what lies under it shows.
  std::string floor = "floor";
  float floor_alpha = 1;
  // false: the floor mirrors nothing (MuJoCo draws a reflective plane's mirror image of the scene,
  // which under a ghost reads as a second ghost).
  bool floor_reflection = true;
  std::vector<Segment> segments;
  std::vector<Marker> markers;
  std::vector<Label> labels;
  std::string caption;  // drawn in the top-left corner (mjr_overlay); "" : none
  std::optional<Inset> inset;
};

// Whether armkin can render here (libOSMesa loads at run time, and the build can write PNG), and if
// not, why, in one line naming the package to install.
bool renderer_available();
std::string renderer_missing();

// The camera every picture uses unless told otherwise: fixed per model, whatever the pose, so
// that two pictures of one model can be compared pixel by pixel. It looks at the arm's
// workspace from the model's own viewing angle (visual/global azimuth and elevation): at the
// first moving body's anchor, raised by a quarter of the arm's reach (the sum of its link
// offsets), from far enough away that a sphere of 0.7 reach around that point fills the view.
Camera default_camera(const mjModel_* m, const Chain& chain);

// A camera from the model's viewing angle that frames the given poses (every joint anchor and
// end frame, grown by 6 cm for the links' thickness) and points: for a figure of a few poses.
// Poses need only be finite (check_pose without the limits).
Camera fit_camera(const mjModel_* m, const Chain& chain, const std::vector<std::vector<double>>& poses,
                  const std::vector<Vec3>& points = {});

// The lesson's view of a few poses of an arm: it looks straight at the arm's plane and puts the
// floor edge-on, so that a gap in the plane shows at its full length and the floor is a line
// where the arm crosses it. The plane is the vertical plane that best fits the poses' joint
// anchors and end frames (for a pan-and-tilt arm such as the SO-101, the plane the shoulder pan
// angle turns the arm into); of its two sides, the one nearer the model's own azimuth. The eye is
// kFloorEyeHeight above the floor (at floor_z), and the camera is as near as it can be while every
// anchor, end frame and point (grown by 6 cm for the links' thickness) lies inside the middle 90 %
// of a width x height picture. Falls back to fit_camera when the poses are too close to vertical
// for a plane (their spread across the floor under 1 cm). Poses need only be finite.
inline constexpr double kFloorEyeHeight = 0.01;  // m
Camera plane_camera(const mjModel_* m, const Chain& chain, const std::vector<std::vector<double>>& poses,
                    const std::vector<Vec3>& points, int width, int height, double floor_z);

// The height of the floor geom named floor (its frame's z, m); 0 when the model has none.
double floor_height(const mjModel_* m, const std::string& floor);

// A pixel position: x to the right and y down from the picture's top-left corner, in pixels (the
// pixel in column i and row j covers [i, i + 1) x [j, j + 1)).
using Pixel = std::array<double, 2>;

// Where camera draws the world point p_W in a width x height picture (MuJoCo's free camera:
// vertical field of view visual/global fovy, the horizontal one from the aspect ratio), whether
// inside the picture or not; none when p_W is not in front of the camera.
std::optional<Pixel> project(const mjModel_* m, const Camera& camera, int width, int height, const Vec3& p_W);

// A colour for markers that no geom of the arm has (geom or material rgba, as drawn and as the
// ghost tints it): of a few saturated candidates (magenta, cyan, yellow, green, orange), the one
// farthest (in RGB) from the nearest arm colour.
Rgba marker_rgba(const mjModel_* m, const Chain& chain, const Rgba& ghost_rgba = RenderConfig{}.ghost_rgba);
// The smallest RGB distance from rgba to a colour of an arm geom, drawn or tinted as a ghost.
double nearest_arm_colour_distance(const mjModel_* m, const Chain& chain, const Rgba& rgba,
                                   const Rgba& ghost_rgba = RenderConfig{}.ghost_rgba);

// Which geom groups are drawn: 0, 1 and 2 (MuJoCo's visual groups); 3 too (where models keep
// collision geoms) when no arm geom is in 0 to 2, as in the mesh-free embedded SO-101. (6) flags.
std::array<unsigned char, 6> drawn_geom_groups(const mjModel_* m, const Chain& chain);

// Checks q for the chain: dof entries, finite, and (with within_limits) within each limited
// joint's range. Throws InputError naming the joint and its range (or the count expected).
void check_pose(const Chain& chain, const std::vector<double>& q, bool within_limits = true);

// Checks that every name is a site or a body of m. Throws InputError naming the sites and bodies.
void check_frames(const mjModel_* m, const std::vector<std::string>& names);

// The camera's bounds for m: its distance at most MuJoCo's far clip plane (visual/map zfar times
// the model's extent, stat.extent: anything farther from the camera is never drawn), and the point
// it looks at within that far clip distance of the model's centre (stat.center). Throws
// InputError naming the bound and the value (finite, distance > 0 and elevation in [-90, 90] too).
void check_camera(const mjModel_* m, const Camera& camera);
double camera_reach_m(const mjModel_* m);  // that far clip distance, m

// Throws InputError when the chain's bodies carry no geom that is drawn (drawn_geom_groups): a
// model without geoms, or one whose mesh files were dropped. Nothing of the arm could show.
void check_arm_drawn(const mjModel_* m, const Chain& chain);

// A renderer kept for several pictures of one model: its OpenGL context, MuJoCo's rendering
// context (shaders, textures, fonts) and one mjData are made once, which is most of the cost of a
// picture. Pictures up to width x height. Use it on the thread that made it (an OSMesa context is
// current per thread).
class Renderer {
 public:
  // Throws InputError for a size out of range, or when the build has no renderer or OpenGL
  // cannot be set up. m is copied; chain must outlive the renderer.
  Renderer(const mjModel_* m, const Chain& chain, int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  // As render() below, with this renderer's context; config's size at most the renderer's.
  Image render(const RenderConfig& config);

 private:
  // Draws config and counts the pixels where a solid arm geom is the nearest thing drawn.
  Image draw(const RenderConfig& config, size_t& arm_pixels);
  struct State;
  const Chain& chain_;
  int width_, height_;
  std::unique_ptr<State> state_;
};

// Checks config against the model and chain (throws InputError: a size out of range, a pose as
// check_pose refuses it, an unknown frame naming the sites and bodies, an inset larger than the
// picture, a camera outside check_camera's bounds, an arm without a drawn geom), then renders.
// A picture in which no pixel shows a solid arm geom (MuJoCo's segmentation pass over the same
// scene: the camera looks away, something opaque hides the arm, or it is under a pixel) is an
// InputError too, not a picture. Throws InputError when the build has no renderer
// (renderer_missing) or OpenGL cannot be set up.
Image render(const mjModel_* m, const Chain& chain, const RenderConfig& config);

}  // namespace armkin::mj
