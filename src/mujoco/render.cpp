// Offscreen pictures by MuJoCo's renderer through OSMesa (see armkin/mujoco/render.hpp).
#include "armkin/mujoco/render.hpp"

#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/physics.hpp"  // copy_model

namespace armkin::mj {

namespace {

// OSMesa (Mesa's software OpenGL) is loaded when first needed, not linked, as MuJoCo's own Python
// does: armkin then runs where Mesa is not installed, and only rendering says what is missing.
// RTLD_GLOBAL, before MuJoCo's OpenGL loader first runs (mjr_makeContext): that loader looks for
// OSMesaGetProcAddress among the process's global symbols. Never unloaded: Mesa keeps
// process-lifetime state (tests/lsan.supp names the library).
using OSMesaContext = struct osmesa_context*;
constexpr unsigned kOsmesaRgba = 0x1908;      // OSMESA_RGBA, GL/osmesa.h
constexpr unsigned kGlUnsignedByte = 0x1401;  // GL_UNSIGNED_BYTE, GL/gl.h
constexpr const char* kOsmesaPackage = "libosmesa6";

struct OsMesa {
  OSMesaContext (*create)(unsigned format, int depth_bits, int stencil_bits, int accum_bits, OSMesaContext share) = nullptr;
  unsigned char (*make_current)(OSMesaContext ctx, void* buffer, unsigned type, int width, int height) = nullptr;
  void (*destroy)(OSMesaContext ctx) = nullptr;
  std::string missing;  // why it is not there, in one line; "" when loaded
};

const OsMesa& osmesa() {
  static const OsMesa lib = [] {
    OsMesa l;
    void* handle = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"})
      if ((handle = dlopen(name, RTLD_NOW | RTLD_GLOBAL))) break;
    if (handle) {
      l.create = reinterpret_cast<decltype(l.create)>(dlsym(handle, "OSMesaCreateContextExt"));
      l.make_current = reinterpret_cast<decltype(l.make_current)>(dlsym(handle, "OSMesaMakeCurrent"));
      l.destroy = reinterpret_cast<decltype(l.destroy)>(dlsym(handle, "OSMesaDestroyContext"));
    }
    if (!handle)
      l.missing = std::string("cannot render: Mesa's offscreen OpenGL library (libOSMesa.so.8) is not "
                              "installed; install ") + kOsmesaPackage + " (Debian: apt-get install " + kOsmesaPackage + ")";
    else if (!l.create || !l.make_current || !l.destroy)
      l.missing = std::string("cannot render: the libOSMesa found lacks OSMesaCreateContextExt; install ") +
                  kOsmesaPackage;
    return l;
  }();
  return lib;
}

}  // namespace

bool renderer_available() { return renderer_missing().empty(); }

std::string renderer_missing() { return osmesa().missing; }

namespace {

double length(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// A site or a body of the model, by name (sites first, as --site comes before --body).
struct FrameRef {
  bool site = true;
  int id = -1;
};

std::vector<std::string> object_names(const mjModel* m, int type, int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i)
    if (const char* n = mj_id2name(m, type, i); n && *n) out.emplace_back(n);
  return out;
}

FrameRef find_frame(const mjModel* m, const std::string& name) {
  if (const int s = mj_name2id(m, mjOBJ_SITE, name.c_str()); s >= 0) return {true, s};
  if (const int b = mj_name2id(m, mjOBJ_BODY, name.c_str()); b >= 0) return {false, b};
  throw InputError("no site or body '" + name + "'; sites: " + join_names(object_names(m, mjOBJ_SITE, m->nsite)) +
                   "; bodies: " + join_names(object_names(m, mjOBJ_BODY, m->nbody)));
}

std::string vec_text(const Vec3& v) {
  return "(" + number_text(v[0]) + ", " + number_text(v[1]) + ", " + number_text(v[2]) + ")";
}

// what: the camera's name in the message ("" for none, as under the CLI's --camera).
void check_camera_in(const mjModel* m, const Camera& c, const std::string& name) {
  const std::string what = name.empty() ? std::string() : name + ": ";
  const bool finite = std::isfinite(c.azimuth_deg) && std::isfinite(c.elevation_deg) && std::isfinite(c.distance_m) &&
                      std::isfinite(c.lookat_W[0]) && std::isfinite(c.lookat_W[1]) && std::isfinite(c.lookat_W[2]);
  if (!finite) throw InputError(what + "every number must be finite");
  if (!(c.distance_m > 0)) throw InputError(what + "the distance must be > 0, got " + number_text(c.distance_m));
  if (c.elevation_deg < -90 || c.elevation_deg > 90)
    throw InputError(what + "the elevation must be from -90 to 90 degrees, got " + number_text(c.elevation_deg));
  const double reach = camera_reach_m(m);
  const std::string limit = number_text(reach) + " m (MuJoCo's far clip plane: visual/map zfar " +
                            number_text(m->vis.map.zfar) + " x the model's extent " + number_text(m->stat.extent) + " m)";
  if (c.distance_m > reach)
    throw InputError(what + "the distance " + number_text(c.distance_m) + " m is beyond what MuJoCo draws; use at most " + limit);
  const Vec3 centre{m->stat.center[0], m->stat.center[1], m->stat.center[2]};
  const double off = length(Vec3{c.lookat_W[0] - centre[0], c.lookat_W[1] - centre[1], c.lookat_W[2] - centre[2]});
  if (!(off <= reach))
    throw InputError(what + "the point looked at " + vec_text(c.lookat_W) + " m is too far from the model's centre " +
                     vec_text(centre) + " m; keep it within " + limit);
}

void check_side(const char* what, int v) {
  if (v < kMinImageSide || v > kMaxImageSide)
    throw InputError(std::string(what) + " must be from " + std::to_string(kMinImageSide) + " to " +
                     std::to_string(kMaxImageSide) + " pixels, got " + std::to_string(v));
}

// The inset's border, in pixels.
constexpr int kInsetBorder = 2;

void check_config(const mjModel* m, const Chain& chain, const RenderConfig& c) {
  check_side("the width", c.width);
  check_side("the height", c.height);
  check_pose(chain, c.q, c.within_limits);
  if (c.ghost) {
    try {
      check_pose(chain, *c.ghost, c.within_limits);
    } catch (const InputError& e) {
      throw InputError(std::string("the ghost pose: ") + e.what());
    }
  }
  for (const auto& f : c.frames) find_frame(m, f);
  if (!(c.triad_length_m > 0) || !std::isfinite(c.triad_length_m))
    throw InputError("the triad length must be a finite number > 0");
  check_arm_drawn(m, chain);
  if (c.camera) check_camera_in(m, *c.camera, "the camera");
  if (c.inset) {
    check_camera_in(m, c.inset->camera, "the inset camera");
    if (c.inset->width < kMinImageSide || c.inset->height < kMinImageSide ||
        c.inset->width + 2 * kInsetBorder > c.width || c.inset->height + 2 * kInsetBorder > c.height)
      throw InputError("the inset (" + std::to_string(c.inset->width) + " x " + std::to_string(c.inset->height) +
                       ") must be at least " + std::to_string(kMinImageSide) + " a side and fit inside the picture");
  }
  if (!(c.floor_alpha >= 0 && c.floor_alpha <= 1)) throw InputError("the floor alpha must be from 0 to 1");
  auto finite3 = [](const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  for (const auto& s : c.segments)
    if (!finite3(s.a_W) || !finite3(s.b_W) || !(s.radius_m > 0)) throw InputError("a segment is not finite");
  for (const auto& t : c.triads) {
    bool ok = finite3(t.p_W) && t.length_m > 0 && std::isfinite(t.length_m);
    for (double v : t.R_W) ok = ok && std::isfinite(v);
    if (!ok) throw InputError("a triad is not finite");
  }
  for (const auto& k : c.markers)
    if (!finite3(k.p_W) || !(k.radius_m > 0)) throw InputError("a marker is not finite");
  for (const auto& l : c.labels)
    if (!finite3(l.p_W)) throw InputError("a label's point is not finite");
}

}  // namespace

void check_frames(const mjModel_* m, const std::vector<std::string>& names) {
  for (const auto& n : names) find_frame(m, n);
}

double camera_reach_m(const mjModel_* m) { return static_cast<double>(m->vis.map.zfar) * m->stat.extent; }

void check_camera(const mjModel_* m, const Camera& camera) { check_camera_in(m, camera, ""); }

void check_arm_drawn(const mjModel_* m, const Chain& chain) {
  const auto groups = drawn_geom_groups(m, chain);
  const std::vector<unsigned char> arm = arm_geoms(m, chain);
  for (int g = 0; g < m->ngeom; ++g)
    if (arm[g] && m->geom_group[g] >= 0 && m->geom_group[g] < 6 && groups[m->geom_group[g]]) return;
  const std::string first = chain.bodies().empty() ? std::string("the arm") : "body '" + chain.bodies().front().name + "'";
  throw InputError("the picture would show none of the arm: " + first + " and the bodies below it carry no geom in " +
                   "the drawn groups 0 to 3 (a model without geoms, or one whose mesh files were dropped)");
}

void check_pose(const Chain& chain, const std::vector<double>& q, bool within_limits) {
  const int n = chain.dof();
  if (static_cast<int>(q.size()) != n)
    throw InputError("needs " + std::to_string(n) + " joint values (" + join_names(chain.coord_names()) + "), got " +
                     std::to_string(q.size()));
  for (int c = 0; c < n; ++c) {
    const ChainJoint& j = chain.joints()[chain.coord_joint()[c]];
    const std::string range = j.limited ? " (its range is [" + number_text(j.lower) + ", " + number_text(j.upper) + "] " +
                                              (j.type == JointType::kSlide ? "m)" : "rad)")
                                        : std::string();
    if (!std::isfinite(q[c])) throw InputError("joint " + j.name + ": " + number_text(q[c]) + " is not finite" + range);
    if (within_limits && j.limited && (q[c] < j.lower || q[c] > j.upper))
      throw InputError("joint " + j.name + ": " + number_text(q[c]) + " is outside its range [" + number_text(j.lower) +
                       ", " + number_text(j.upper) + "] " + (j.type == JointType::kSlide ? "m" : "rad"));
  }
}

Camera default_camera(const mjModel_* m, const Chain& chain) {
  // The first joint's anchor with every joint at qpos0, and the reach: the link offsets after the
  // first moving body, end to end.
  std::vector<double> q0(chain.dof());
  for (int c = 0; c < chain.dof(); ++c) q0[c] = chain.joints()[chain.coord_joint()[c]].qpos0;
  FkWorkspace ws(chain);
  forward_kinematics(chain, q0.data(), ws);
  const Vec3 anchor = chain.joints().empty() ? Vec3{0, 0, 0} : ws.anchor_W[0];
  double reach = 0;
  for (int i = 1; i < chain.num_link_offsets(); ++i) reach += length(chain.link_offset(i).pos);
  if (!(reach > 0)) reach = std::max(0.1, static_cast<double>(m->stat.extent));
  Camera c;
  c.azimuth_deg = m->vis.global.azimuth;
  c.elevation_deg = m->vis.global.elevation;
  const double half_fov = 0.5 * m->vis.global.fovy * M_PI / 180;
  c.distance_m = 0.85 * reach / std::sin(half_fov);
  c.lookat_W = {anchor[0], anchor[1], anchor[2] + reach / 4};
  return c;
}

Camera fit_camera(const mjModel_* m, const Chain& chain, const std::vector<std::vector<double>>& poses,
                  const std::vector<Vec3>& points) {
  // Every joint anchor and end frame of the poses, and the points: their bounding box's centre,
  // and the largest distance from it, grown by the arm's thickness.
  std::vector<Vec3> all = points;
  FkWorkspace ws(chain);
  for (const auto& q : poses) {
    check_pose(chain, q, false);
    forward_kinematics(chain, q.data(), ws);
    for (const auto& a : ws.anchor_W) all.push_back(a);
    all.push_back(ws.p_WE);
  }
  Camera c = default_camera(m, chain);
  if (all.empty()) return c;
  Vec3 lo = all[0], hi = all[0];
  for (const auto& p : all)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  const Vec3 centre{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  double r = 0;
  for (const auto& p : all) r = std::max(r, length(Vec3{p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]}));
  r += 0.06;
  const double half_fov = 0.5 * m->vis.global.fovy * M_PI / 180;
  c.lookat_W = centre;
  c.distance_m = r / std::sin(half_fov);
  return c;
}

double floor_height(const mjModel_* m, const std::string& floor) {
  const int id = floor.empty() ? -1 : mj_name2id(m, mjOBJ_GEOM, floor.c_str());
  if (id < 0) return 0;
  // A floor is a geom of the world body: its frame is its model position.
  return m->geom_pos[3 * id + 2];
}

namespace {

// The free camera's frame (as mjv_updateCamera makes it): forward from azimuth and elevation, up
// in the vertical plane through forward, the eye distance behind the point looked at.
struct CameraFrame {
  Vec3 eye{}, forward{}, up{}, right{};
};

CameraFrame camera_frame(const Camera& c) {
  const double az = c.azimuth_deg * M_PI / 180, el = c.elevation_deg * M_PI / 180;
  const double ca = std::cos(az), sa = std::sin(az), ce = std::cos(el), se = std::sin(el);
  CameraFrame f;
  f.forward = {ce * ca, ce * sa, se};
  f.up = {-se * ca, -se * sa, ce};
  f.right = {f.forward[1] * f.up[2] - f.forward[2] * f.up[1], f.forward[2] * f.up[0] - f.forward[0] * f.up[2],
             f.forward[0] * f.up[1] - f.forward[1] * f.up[0]};
  for (int i = 0; i < 3; ++i) f.eye[i] = c.lookat_W[i] - c.distance_m * f.forward[i];
  return f;
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::optional<Pixel> project(const mjModel_* m, const Camera& camera, int width, int height, const Vec3& p_W) {
  const CameraFrame f = camera_frame(camera);
  const Vec3 v{p_W[0] - f.eye[0], p_W[1] - f.eye[1], p_W[2] - f.eye[2]};
  const double z = dot(v, f.forward);
  if (!(z > 0)) return std::nullopt;
  // mjr_render's frustum: half height tan(fovy / 2) at unit depth, half width that times the
  // viewport's aspect ratio, centred.
  const double t = std::tan(0.5 * m->vis.global.fovy * M_PI / 180);
  const double aspect = static_cast<double>(width) / height;
  const double xn = dot(v, f.right) / (z * t * aspect), yn = dot(v, f.up) / (z * t);  // -1 to 1 across
  return Pixel{0.5 * width * (1 + xn), 0.5 * height * (1 - yn)};
}

Camera plane_camera(const mjModel_* m, const Chain& chain, const std::vector<std::vector<double>>& poses,
                    const std::vector<Vec3>& points, int width, int height, double floor_z) {
  std::vector<Vec3> arm;
  FkWorkspace ws(chain);
  for (const auto& q : poses) {
    check_pose(chain, q, false);
    forward_kinematics(chain, q.data(), ws);
    for (const auto& a : ws.anchor_W) arm.push_back(a);
    arm.push_back(ws.p_WE);
  }
  if (arm.empty()) return fit_camera(m, chain, poses, points);
  // The vertical plane through the arm's points: the principal direction of their spread across
  // the floor (x, y). Its normal is the direction the camera looks along.
  double mx = 0, my = 0;
  for (const auto& p : arm) mx += p[0], my += p[1];
  mx /= static_cast<double>(arm.size()), my /= static_cast<double>(arm.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : arm) {
    const double dx = p[0] - mx, dy = p[1] - my;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
  }
  const double n = static_cast<double>(arm.size());
  const double along = 0.5 * std::atan2(2 * sxy, sxx - syy);  // the principal axis's angle
  const double spread = std::sqrt(std::max(0.0, 0.5 * (sxx + syy) + std::hypot(0.5 * (sxx - syy), sxy)) / n);
  if (!(spread >= 0.01)) return fit_camera(m, chain, poses, points);
  // Look along the plane's normal, from the side nearer the model's own view.
  const double model_az = m->vis.global.azimuth * M_PI / 180;
  double az = along + M_PI / 2;
  if (std::cos(az - model_az) < 0) az += M_PI;
  Camera c;
  c.azimuth_deg = std::remainder(az * 180 / M_PI, 360.0);

  std::vector<Vec3> all = arm;
  all.insert(all.end(), points.begin(), points.end());
  Vec3 lo = all[0], hi = all[0];
  for (const auto& p : all)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  constexpr double kThickness = 0.06;
  c.lookat_W = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  const double t = std::tan(0.5 * m->vis.global.fovy * M_PI / 180);
  const double aspect = static_cast<double>(width) / height;
  // The distance that fits every point: grown until each (grown by the thickness across the
  // view) projects inside the middle 90 %; the elevation puts the eye kFloorEyeHeight above the
  // floor at that distance. A few rounds settle both.
  double half = 0;
  for (const auto& p : all) half = std::max(half, length(Vec3{p[0] - c.lookat_W[0], p[1] - c.lookat_W[1], p[2] - c.lookat_W[2]}));
  // The elevation that puts the eye kFloorEyeHeight above the floor, and then the largest of
  // |x| / (t aspect) and |y| / t at unit depth over the points grown by the thickness: 1 is the
  // picture's edge.
  auto fit = [&](Camera& cam) {
    const double rise = cam.lookat_W[2] - (floor_z + kFloorEyeHeight);
    cam.elevation_deg = std::asin(std::clamp(rise / cam.distance_m, -1.0, 1.0)) * 180 / M_PI;
    const CameraFrame f = camera_frame(cam);
    double need = 0;
    for (const auto& p : all) {
      const Vec3 v{p[0] - f.eye[0], p[1] - f.eye[1], p[2] - f.eye[2]};
      const double z = dot(v, f.forward) - kThickness;
      if (!(z > 0)) return 2.0;
      need = std::max({need, (std::abs(dot(v, f.right)) + kThickness) / (z * t * aspect),
                       (std::abs(dot(v, f.up)) + kThickness) / (z * t)});
    }
    return need;
  };
  c.distance_m = 2 * (half + kThickness) / (t * std::min(aspect, 1.0)) + half;
  for (int round = 0; round < 20; ++round) {
    const double need = fit(c);
    if (need >= 0.8 && need <= 0.9) break;
    c.distance_m *= std::clamp(need / 0.85, 0.5, 2.0);
  }
  for (int round = 0; round < 60 && fit(c) > 0.9; ++round) c.distance_m *= 1.05;
  const double reach = camera_reach_m(m);
  c.distance_m = std::min(c.distance_m, reach);
  return c;
}

namespace {

// The colours an arm geom is drawn in: its material's rgba when it has one (MuJoCo draws a
// material's colour over the geom's default), else its own.
std::vector<Rgba> arm_colours(const mjModel_* m, const Chain& chain, const Rgba& ghost) {
  std::vector<Rgba> out;
  const std::vector<unsigned char> arm = arm_geoms(m, chain);
  const auto groups = drawn_geom_groups(m, chain);
  for (int g = 0; g < m->ngeom; ++g) {
    const int group = m->geom_group[g];
    if (!arm[g] || group < 0 || group >= 6 || !groups[group]) continue;
    const int mat = m->geom_matid[g];
    const float* src = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
    Rgba c{src[0], src[1], src[2], src[3]};
    out.push_back(c);
    Rgba tinted = c;  // as build_scene tints the ghost
    for (int k = 0; k < 3; ++k) tinted[k] = 0.5f * c[k] + 0.5f * ghost[k];
    out.push_back(tinted);
  }
  return out;
}

}  // namespace

double nearest_arm_colour_distance(const mjModel_* m, const Chain& chain, const Rgba& rgba, const Rgba& ghost_rgba) {
  double best = INFINITY;
  for (const auto& c : arm_colours(m, chain, ghost_rgba))
    best = std::min(best, std::sqrt(std::pow(c[0] - rgba[0], 2) + std::pow(c[1] - rgba[1], 2) + std::pow(c[2] - rgba[2], 2)));
  return best;
}

Rgba marker_rgba(const mjModel_* m, const Chain& chain, const Rgba& ghost_rgba) {
  static constexpr Rgba kCandidates[] = {
      {1.0f, 0.1f, 0.9f, 1}, {0.0f, 0.9f, 0.9f, 1}, {1.0f, 0.9f, 0.0f, 1}, {0.1f, 0.9f, 0.1f, 1}, {1.0f, 0.5f, 0.0f, 1}};
  Rgba best = kCandidates[0];
  double best_d = -1;
  for (const auto& c : kCandidates)
    if (const double d = nearest_arm_colour_distance(m, chain, c, ghost_rgba); d > best_d) best = c, best_d = d;
  return best;
}

std::array<unsigned char, 6> drawn_geom_groups(const mjModel_* m, const Chain& chain) {
  std::array<unsigned char, 6> on{1, 1, 1, 0, 0, 0};
  const std::vector<unsigned char> arm = arm_geoms(m, chain);
  bool visual = false;
  for (int g = 0; g < m->ngeom; ++g) visual |= arm[g] && m->geom_group[g] >= 0 && m->geom_group[g] <= 2;
  if (!visual) on[3] = 1;
  return on;
}

namespace {

// The OpenGL side of one picture: an OSMesa context drawing into our own buffer, and MuJoCo's
// rendering context and scene. Everything is released in reverse order.
class Gl {
 public:
  Gl(const mjModel* m, int width, int height)
      : pixels_(static_cast<size_t>(width) * height * 4), width_(width), height_(height) {
    ctx_ = gl_.create(kOsmesaRgba, 24, 8, 0, nullptr);
    if (!ctx_) throw InputError("OSMesa could not create an OpenGL context");
    if (!gl_.make_current(ctx_, pixels_.data(), kGlUnsignedByte, width, height)) {
      gl_.destroy(ctx_);
      throw InputError("OSMesa could not make its OpenGL context current");
    }
    mjr_defaultContext(&con_);
    mjr_makeContext(m, &con_, mjFONTSCALE_150);
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    mjv_defaultScene(&scn_);
    mjv_makeScene(m, &scn_, 4000);
    made_ = true;
    if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < width || con_.offHeight < height)
      throw InputError("MuJoCo could not make an offscreen buffer of " + std::to_string(width) + " x " +
                       std::to_string(height) + " pixels");
  }
  ~Gl() {
    if (made_) {
      mjv_freeScene(&scn_);
      mjr_freeContext(&con_);
    }
    gl_.make_current(nullptr, nullptr, kGlUnsignedByte, 0, 0);
    gl_.destroy(ctx_);
  }
  Gl(const Gl&) = delete;
  Gl& operator=(const Gl&) = delete;

  // Another renderer on this thread may have made its own context current.
  void make_current() {
    if (!gl_.make_current(ctx_, pixels_.data(), kGlUnsignedByte, width_, height_))
      throw InputError("OSMesa could not make its OpenGL context current");
  }

  mjrContext con_;
  mjvScene scn_;

 private:
  const OsMesa& gl_ = osmesa();  // loaded: the renderer checks renderer_available() first
  std::vector<unsigned char> pixels_;
  int width_, height_;
  OSMesaContext ctx_ = nullptr;
  bool made_ = false;
};

mjvGeom* next_geom(mjvScene& scn) {
  if (scn.ngeom >= scn.maxgeom) throw InputError("the scene has too many geoms to draw");
  return &scn.geoms[scn.ngeom++];
}

// A rotation whose z axis is the unit vector z (row-major, as mjvGeom.mat): for arrows and rods,
// which MuJoCo draws along their local z.
void frame_along(const double z[3], mjtNum mat[9]) {
  const double a[3] = {std::abs(z[0]) < 0.9 ? 1.0 : 0.0, std::abs(z[0]) < 0.9 ? 0.0 : 1.0, 0.0};
  double x[3] = {a[1] * z[2] - a[2] * z[1], a[2] * z[0] - a[0] * z[2], a[0] * z[1] - a[1] * z[0]};
  const double nx = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& v : x) v /= nx;
  const double y[3] = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
  for (int r = 0; r < 3; ++r) {
    mat[3 * r + 0] = x[r];
    mat[3 * r + 1] = y[r];
    mat[3 * r + 2] = z[r];
  }
}

// A rod (capsule) or an arrow from a to b.
void add_connector(mjvScene& scn, int type, double radius, const double a[3], const double b[3], const float rgba[4]) {
  double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(len > 0)) return;
  for (double& v : d) v /= len;
  mjtNum mat[9];
  frame_along(d, mat);
  mjvGeom* g = next_geom(scn);
  if (type == mjGEOM_ARROW) {
    const mjtNum size[3] = {radius, radius, len};
    const mjtNum pos[3] = {a[0], a[1], a[2]};
    mjv_initGeom(g, mjGEOM_ARROW, size, pos, mat, rgba);
  } else {
    const mjtNum size[3] = {radius, 0.5 * len, 0};
    const mjtNum pos[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    mjv_initGeom(g, mjGEOM_CAPSULE, size, pos, mat, rgba);
  }
  g->category = mjCAT_DECOR;
}

void set_pose(const mjModel* m, mjData* d, const Chain& chain, const std::vector<double>& q) {
  chain_to_qpos(chain, m->qpos0, m->nq, q.data(), d->qpos);
  mj_kinematics(m, d);
  mj_camlight(m, d);  // the lights and cameras that move with bodies
}

// Builds the scene of config as seen by camera: the solid arm, the translucent floor, the
// decorations, then the ghost. One mjData serves both poses (the SO-101's is 160 MB): the solid
// pose's geoms and frames are taken before the ghost's pose is set.
void build_scene(const mjModel* m, mjData* d, const Chain& chain, const RenderConfig& c, const mjvOption& opt,
                 const Camera& camera, mjvScene& scn) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = camera.azimuth_deg;
  cam.elevation = camera.elevation_deg;
  cam.distance = camera.distance_m;
  for (int i = 0; i < 3; ++i) cam.lookat[i] = camera.lookat_W[i];
  mjvPerturb pert;
  mjv_defaultPerturb(&pert);
  set_pose(m, d, chain, c.q);
  mjv_updateScene(m, d, &opt, &pert, &cam, mjCAT_ALL, &scn);
  scn.flags[mjRND_REFLECTION] = c.floor_reflection ? 1 : 0;  // the scene is reused: set every time

  const int floor = c.floor.empty() ? -1 : mj_name2id(m, mjOBJ_GEOM, c.floor.c_str());
  if (floor >= 0 && c.floor_alpha < 1)
    for (int i = 0; i < scn.ngeom; ++i) {
      mjvGeom& g = scn.geoms[i];
      if (g.objtype != mjOBJ_GEOM || g.objid != floor) continue;
      g.rgba[3] = c.floor_alpha;
      g.reflectance = 0;
      g.transparent = 1;
    }

  // Triads: x red, y green, z blue, along the columns of the frame's rotation.
  static const float kAxisRgba[3][4] = {{0.9f, 0.1f, 0.1f, 1}, {0.1f, 0.8f, 0.1f, 1}, {0.15f, 0.3f, 1.0f, 1}};
  auto triad = [&scn](const mjtNum* p, const mjtNum* R, double length) {
    for (int axis = 0; axis < 3; ++axis) {
      const double tip[3] = {p[0] + length * R[axis], p[1] + length * R[3 + axis], p[2] + length * R[6 + axis]};
      add_connector(scn, mjGEOM_ARROW, 0.06 * length, p, tip, kAxisRgba[axis]);
    }
  };
  for (const auto& name : c.frames) {
    const FrameRef f = find_frame(m, name);
    triad(f.site ? d->site_xpos + 3 * f.id : d->xpos + 3 * f.id, f.site ? d->site_xmat + 9 * f.id : d->xmat + 9 * f.id,
          c.triad_length_m);
  }
  for (const auto& t : c.triads) triad(t.p_W.data(), t.R_W.data(), t.length_m);
  for (const auto& s : c.segments) add_connector(scn, mjGEOM_CAPSULE, s.radius_m, s.a_W.data(), s.b_W.data(), s.rgba.data());
  for (const auto& k : c.markers) {
    const mjtNum size[3] = {k.radius_m, k.radius_m, k.radius_m};
    mjvGeom* g = next_geom(scn);
    mjv_initGeom(g, mjGEOM_SPHERE, size, k.p_W.data(), nullptr, k.rgba.data());
    g->category = mjCAT_DECOR;
  }
  for (const auto& l : c.labels) {
    const mjtNum size[3] = {0.01, 0.01, 0.01};
    mjvGeom* g = next_geom(scn);
    mjv_initGeom(g, mjGEOM_LABEL, size, l.p_W.data(), nullptr, l.rgba.data());
    g->category = mjCAT_DECOR;
    std::snprintf(g->label, sizeof g->label, "%s", l.text.c_str());
  }

  if (c.ghost) {
    set_pose(m, d, chain, *c.ghost);
    const int first = scn.ngeom;
    mjv_addGeoms(m, d, &opt, &pert, mjCAT_DYNAMIC, &scn);
    for (int i = first; i < scn.ngeom; ++i) {
      mjvGeom& g = scn.geoms[i];
      for (int k = 0; k < 3; ++k) g.rgba[k] = 0.5f * g.rgba[k] + 0.5f * c.ghost_rgba[k];
      g.rgba[3] = c.ghost_rgba[3];
      g.reflectance = 0;
      g.transparent = 1;
      g.segid = -1;
    }
  }
}

// Reads the viewport's pixels (OpenGL's rows run from the bottom) into rows from the top.
Image read_pixels(const mjrContext& con, int width, int height) {
  std::vector<unsigned char> up(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(up.data(), nullptr, mjrRect{0, 0, width, height}, &con);
  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(up.size());
  const size_t row = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y) std::memcpy(&img.rgb[y * row], &up[(height - 1 - y) * row], row);
  return img;
}

// MuJoCo's segmentation pass paints each geom in the colour segid + 1 (bytes red, green, blue
// from the lowest), without lighting or multisampling: the arm pure red, anything else pure green.
constexpr int kArmSegid = 0xFF - 1;
constexpr int kOtherSegid = 0xFF00 - 1;

// The pixels where a solid arm geom is the nearest thing drawn: the scene just drawn again in
// segmentation colours. Translucent geoms (a see-through floor, the ghost, a plane seen from
// behind, as the drawing pass marked them) hide nothing and are left out.
size_t arm_pixels(mjvScene& scn, const mjrContext& con, const std::vector<unsigned char>& arm, int width, int height) {
  for (int i = 0; i < scn.ngeom; ++i) {
    mjvGeom& g = scn.geoms[i];
    const bool is_arm = g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < static_cast<int>(arm.size()) && arm[g.objid];
    g.segid = g.transparent || g.rgba[3] < 0.995f ? -1 : is_arm ? kArmSegid : kOtherSegid;
  }
  scn.flags[mjRND_SEGMENT] = scn.flags[mjRND_IDCOLOR] = 1;
  mjr_render(mjrRect{0, 0, width, height}, &scn, &con);
  scn.flags[mjRND_SEGMENT] = scn.flags[mjRND_IDCOLOR] = 0;
  std::vector<unsigned char> rgb(static_cast<size_t>(width) * height * 3);
  mjr_readPixels(rgb.data(), nullptr, mjrRect{0, 0, width, height}, &con);
  size_t n = 0;
  for (size_t i = 0; i < rgb.size(); i += 3) n += rgb[i] == 255 && rgb[i + 1] == 0 && rgb[i + 2] == 0;
  return n;
}

}  // namespace

struct Renderer::State {
  ModelPtr model;  // the copy whose offscreen size is the renderer's
  DataPtr data;
  std::unique_ptr<Gl> gl;
  mjvOption opt;
  std::vector<unsigned char> arm;  // arm_geoms
};

Renderer::Renderer(const mjModel_* m, const Chain& chain, int width, int height)
    : chain_(chain), width_(width), height_(height), state_(std::make_unique<State>()) {
  if (!renderer_available()) throw InputError(renderer_missing());
  check_side("the width", width);
  check_side("the height", height);
  // The offscreen buffer is sized from the model's visual/global offwidth and offheight (640 x
  // 480 unless the file says otherwise): set them, on a copy, to the renderer's size.
  state_->model = copy_model(m);
  mjModel* mc = state_->model.get();
  mc->vis.global.offwidth = width;
  mc->vis.global.offheight = height;
  state_->data = make_data(mc);
  if (!state_->data) throw InputError("MuJoCo could not allocate mjData for this model");
  state_->gl = std::make_unique<Gl>(mc, width, height);
  mjv_defaultOption(&state_->opt);
  state_->arm = arm_geoms(mc, chain);
  const auto groups = drawn_geom_groups(mc, chain);
  for (int i = 0; i < mjNGROUP; ++i) {
    state_->opt.geomgroup[i] = i < 6 ? groups[i] : 0;
    state_->opt.sitegroup[i] = 0;  // frames are drawn as triads, when asked
  }
  // The first frame a context draws differs from every later one in a few hundred pixels (state
  // that OpenGL or MuJoCo sets up on first use); draw one that nobody sees, so that a picture's
  // bytes do not depend on whether it was the renderer's first.
  std::vector<double> q0(chain.dof());
  for (int k = 0; k < chain.dof(); ++k) q0[k] = chain.joints()[chain.coord_joint()[k]].qpos0;
  RenderConfig warm;
  warm.width = width;
  warm.height = height;
  warm.q = q0;
  warm.within_limits = false;
  size_t unused = 0;
  (void)draw(warm, unused);
}

Renderer::~Renderer() = default;

Image Renderer::render(const RenderConfig& c) {
  const mjModel* m = state_->model.get();
  check_config(m, chain_, c);
  size_t shown = 0;
  Image img = draw(c, shown);
  if (shown == 0) {
    const Camera camera = c.camera ? *c.camera : default_camera(m, chain_);
    throw InputError("the picture would show none of the arm: no pixel of its geoms is in view of the camera (azimuth " +
                     number_text(camera.azimuth_deg) + " deg, elevation " + number_text(camera.elevation_deg) +
                     " deg, distance " + number_text(camera.distance_m) + " m, looking at " + vec_text(camera.lookat_W) +
                     " m): it looks away from the arm, something opaque hides it, or the arm is smaller than a pixel");
  }
  return img;
}

Image Renderer::draw(const RenderConfig& c, size_t& shown) {
  const mjModel* m = state_->model.get();
  if (c.width > width_ || c.height > height_)
    throw InputError("the picture (" + std::to_string(c.width) + " x " + std::to_string(c.height) +
                     ") is larger than the renderer's buffer (" + std::to_string(width_) + " x " +
                     std::to_string(height_) + ")");
  Gl& gl = *state_->gl;
  gl.make_current();
  mjData* d = state_->data.get();

  const Camera camera = c.camera ? *c.camera : default_camera(m, chain_);
  build_scene(m, d, chain_, c, state_->opt, camera, gl.scn_);
  const mjrRect full{0, 0, c.width, c.height};
  mjr_render(full, &gl.scn_, &gl.con_);
  if (!c.caption.empty()) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, full, c.caption.c_str(), nullptr, &gl.con_);
  Image img = read_pixels(gl.con_, c.width, c.height);
  shown = arm_pixels(gl.scn_, gl.con_, state_->arm, c.width, c.height);

  if (c.inset) {
    // The close view, drawn into the buffer's bottom-left corner, read back and pasted into the
    // picture's top-right corner inside a white border.
    const int w = c.inset->width, h = c.inset->height;
    build_scene(m, d, chain_, c, state_->opt, c.inset->camera, gl.scn_);
    mjr_render(mjrRect{0, 0, w, h}, &gl.scn_, &gl.con_);
    const Image inset = read_pixels(gl.con_, w, h);
    const int x0 = c.width - w - 2 * kInsetBorder, y0 = 0;
    for (int y = 0; y < h + 2 * kInsetBorder; ++y)
      for (int x = 0; x < w + 2 * kInsetBorder; ++x) {
        unsigned char* dst = &img.rgb[(static_cast<size_t>(y0 + y) * c.width + x0 + x) * 3];
        const bool border = x < kInsetBorder || y < kInsetBorder || x >= w + kInsetBorder || y >= h + kInsetBorder;
        if (border) {
          dst[0] = dst[1] = dst[2] = 255;
        } else {
          std::memcpy(dst, &inset.rgb[(static_cast<size_t>(y - kInsetBorder) * w + x - kInsetBorder) * 3], 3);
        }
      }
  }
  return img;
}

Image render(const mjModel_* m, const Chain& chain, const RenderConfig& c) {
  check_config(m, chain, c);
  Renderer r(m, chain, c.width, c.height);
  return r.render(c);
}

}  // namespace armkin::mj
