#include "armkin/experiments/lesson/report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>  // fmt::join

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <optional>

#include "armkin/fk.hpp"
#include "armkin/mujoco/model.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/physics.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "armkin/experiments/figures/svg.hpp"
#include "armkin/experiments/render.hpp"
#include "armkin/experiments/tables.hpp"
#include "armkin/files.hpp"

namespace armkin::experiments::lesson {

namespace {

namespace fs = std::filesystem;
using armkin::IkStatus;
using experiments::LessonFigureId;
using experiments::LessonResult;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// CPU seconds of the whole process (every thread, llvmpipe's included): what the pictures cost
// on a machine shared with other work, where wall time says more about the neighbours.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Figure make_figure(std::string file, std::string caption, std::string svg) {
  return {std::move(file), std::move(caption), std::move(svg), {}, 0, 0};
}

svg::Series series(std::string name, std::string color = "", bool dashed = false) {
  svg::Series s;
  s.name = std::move(name);
  s.color = std::move(color);
  s.dashed = dashed;
  return s;
}
svg::Axis axis(std::string title, bool log, double min = NAN, double max = NAN) {
  svg::Axis a;
  a.title = std::move(title);
  a.log = log;
  a.min = min;
  a.max = max;
  return a;
}
svg::Group group(std::string name, std::vector<double> values, std::string color) {
  svg::Group g;
  g.name = std::move(name);
  g.values = std::move(values);
  g.color = std::move(color);
  return g;
}

// The pictures of the arm: one renderer for the run (its OpenGL and MuJoCo contexts are most of
// a picture's cost), made at the first picture.
struct Run {
  std::string model;
  bool render = true;
  static constexpr int kPictureWidth = 640, kPictureHeight = 480;
  std::optional<mj::Arm> arm;
  std::unique_ptr<mj::Renderer> renderer;
  double render_seconds = 0, render_cpu_seconds = 0;
  nlohmann::json pictures = nlohmann::json::array();  // results.json's entries, in the order drawn
  std::vector<std::string> files;                     // their file names
  bool can_render() const { return render && mj::renderer_available(); }
  // The full model (meshes and all, as the physics loads it), whatever the kinematics dropped.
  const mj::Arm& the_arm() {
    if (!arm) arm = mj::load_arm(model, ChainSpec{}, {mj::ModelUse::kPhysics});
    return *arm;
  }
  mj::Renderer& the_renderer() {
    if (!renderer) renderer = std::make_unique<mj::Renderer>(the_arm().model.get(), the_arm().chain, kPictureWidth, kPictureHeight);
    return *renderer;
  }
  // config's camera must be set; its size is the picture's (kPictureWidth x kPictureHeight).
  Figure picture(std::string file, std::string caption, mj::RenderConfig config, const std::optional<Vec3>& target) {
    const auto t0 = Clock::now();
    const double cpu0 = process_cpu_seconds();
    config.width = kPictureWidth;
    config.height = kPictureHeight;
    Figure f;
    f.file = std::move(file);
    f.caption = std::move(caption);
    f.png = mj::encode_png(the_renderer().render(config));
    f.width = kPictureWidth;
    f.height = kPictureHeight;
    add_entry(f, *config.camera, picture_points(the_arm(), config, *config.camera, target));
    render_seconds += seconds_since(t0);
    render_cpu_seconds += process_cpu_seconds() - cpu0;
    return f;
  }
  nlohmann::json& add_entry(const Figure& f, const mj::Camera& camera, nlohmann::json points) {
    files.push_back(f.file);
    pictures.push_back({{"file", f.file},
                        {"caption", f.caption},
                        {"camera", camera_json(camera)},
                        {"points", std::move(points)},
                        {"size", {f.width, f.height}}});
    return pictures.back();
  }
};

std::string eps_figure(const experiments::EpsSweepResult& r) {
  svg::LineChart c;
  c.title = "The finite-difference valley";
  c.x = axis("step eps (rad)", true);
  c.y = axis("worst |J - mj_jacSite| over the poses (m/rad)", true);
  svg::Series fwd = series("forward difference"), cen = series("central difference"), cs = series("complex step"),
              les = series("lesson, forward", "#777777", true);
  for (const auto& row : r.rows) {
    fwd.x.push_back(row.eps), fwd.y.push_back(row.forward);
    cen.x.push_back(row.eps), cen.y.push_back(row.central);
    cs.x.push_back(row.eps), cs.y.push_back(row.complex_step);
  }
  for (const auto& f : experiments::lesson_forward_column()) les.x.push_back(f.at), les.y.push_back(f.value);
  c.series = {fwd, cen, cs, les};
  c.vlines = {{r.sqrt_machine_eps, "sqrt(machine eps)"}};
  return svg::line_chart(c);
}

// "Reachable is not usable": the deepest target below the floor, the arm at its IK solution
// through the (translucent) floor.
void below_floor_picture(Run& run, Section& s, const experiments::IkBatchResult& r) {
  int k = -1;
  for (size_t i = 0; i < r.target.size() && i < r.q.size(); ++i)
    if (i < r.is_below_floor.size() && r.is_below_floor[i] && (k < 0 || r.target[i][2] < r.target[k][2]))
      k = static_cast<int>(i);
  if (k < 0) return;
  const mj::Arm& arm = run.the_arm();
  mj::RenderConfig c;
  c.q = r.q[k];
  c.within_limits = false;
  add_target(c, arm, r.target[k], false);
  const double floor_z = mj::floor_height(arm.model.get(), c.floor);
  c.camera = mj::plane_camera(arm.model.get(), arm.chain, {c.q}, {r.target[k], Vec3{r.target[k][0], r.target[k][1], floor_z}},
                              Run::kPictureWidth, Run::kPictureHeight, floor_z);
  s.figures.push_back(run.picture(
      "usable-below-floor.png",
      fmt::format("Target {} lies {:.0f} mm below the floor (the marker; the floor seen edge-on): the IK solution "
                  "reaches it, so it counts as reachable, but the arm passes through the floor (drawn translucent) to "
                  "get there; ik --usable turns such a solution down",
                  k, 1e3 * (floor_z - r.target[k][2])),
      c, r.target[k]));
}

// The times of the filmstrip's frames, s: the settle run's start, its first moves, and its end.
const std::vector<double> kStripFrames{0, 0.05, 0.1, 0.25, 0.5, 1, 2};
constexpr int kStripFrameWidth = 280, kStripFrameHeight = 360;

// The worst floor-contact settle as a filmstrip: the same run again (same model, kp, start and
// gravity compensation as the settle section; the physics is deterministic, so its last frame is
// the settled pose of settle-contact.png), stopped at each frame time, every frame drawn from one
// camera that frames them all, side by side in one picture.
void contact_strip(Run& run, Section& s, const experiments::SettleResult& r, const experiments::PoseRecord& p,
                   const std::string& setting) {
  if (r.compensate) return;  // its servo targets are not kept: the run cannot be replayed
  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_seconds();
  const mj::Arm& arm = run.the_arm();
  mj::ModelPtr model = mj::copy_model(arm.model.get());
  mj::Servos servos = mj::find_servos(model.get(), arm.chain);
  if (servos.kp.front() != r.kp) mj::set_servo_kp(model.get(), servos, r.kp);
  mj::SettleWorkspace ws(model.get(), arm.chain, "floor");
  mj::SettleOptions options;
  options.gravity_comp = r.gravity_comp;
  options.start_at_command = r.start == experiments::SettleStart::kSolution;
  std::vector<double> times;
  for (const double t : kStripFrames)
    if (t < r.seconds) times.push_back(t);
  times.push_back(r.seconds);
  std::vector<std::vector<double>> frames;
  for (const double t : times) {
    if (t == 0) {
      std::vector<double> q0(arm.chain.dof());
      for (int k = 0; k < arm.chain.dof(); ++k) q0[k] = arm.chain.joints()[arm.chain.coord_joint()[k]].qpos0;
      frames.push_back(options.start_at_command ? p.q_cmd : q0);
      continue;
    }
    options.seconds = t;
    mj::SettleOutcome out;
    mj::settle(model.get(), arm.chain, servos, p.q_cmd.data(), options, ws, out);
    frames.push_back(out.q);
  }
  std::vector<std::vector<double>> poses = frames;
  poses.push_back(p.q_cmd);
  const double floor_z = mj::floor_height(arm.model.get(), "floor");
  const mj::Camera camera = mj::plane_camera(arm.model.get(), arm.chain, poses, {p.target}, kStripFrameWidth,
                                             kStripFrameHeight, floor_z);
  mj::Image strip;
  strip.width = kStripFrameWidth * static_cast<int>(frames.size());
  strip.height = kStripFrameHeight;
  strip.rgb.assign(static_cast<size_t>(strip.width) * strip.height * 3, 0);
  nlohmann::json frame_points = nlohmann::json::array(), gaps = nlohmann::json::array();
  for (size_t i = 0; i < frames.size(); ++i) {
    mj::RenderConfig c;
    c.width = kStripFrameWidth;
    c.height = kStripFrameHeight;
    c.q = frames[i];
    c.ghost = p.q_cmd;
    c.within_limits = false;
    c.camera = camera;
    // The gap in the frame's caption: a label at the rod's middle would run off a narrow frame.
    add_target(c, arm, p.target, true, false);
    FkWorkspace fk(arm.chain);
    forward_kinematics(arm.chain, frames[i].data(), fk);
    const double gap = std::sqrt(std::pow(fk.p_WE[0] - p.target[0], 2) + std::pow(fk.p_WE[1] - p.target[1], 2) +
                                 std::pow(fk.p_WE[2] - p.target[2], 2));
    c.caption = fmt::format("{:g} s: {:.1f} mm", times[i], 1e3 * gap);
    const mj::Image img = run.the_renderer().render(c);
    const size_t x0 = i * kStripFrameWidth;
    for (int y = 0; y < img.height; ++y)
      std::memcpy(&strip.rgb[(static_cast<size_t>(y) * strip.width + x0) * 3], &img.rgb[static_cast<size_t>(y) * img.width * 3],
                  static_cast<size_t>(img.width) * 3);
    // The frame's points, moved to its place in the strip.
    nlohmann::json pts = picture_points(arm, c, camera, p.target);
    for (auto& [name, v] : pts.items())
      if (v.is_array()) v[0] = v[0].get<double>() + static_cast<double>(x0);
    frame_points.push_back(pts);
    gaps.push_back(gap);
  }
  Figure f;
  f.file = "settle-contact-strip.png";
  f.caption = fmt::format("The worst floor-contact settle (target {}) frame by frame, at {} s: the commanded solution "
                          "as the ghost, the arm solid as the physics moves it, the rod from the target to the tool, "
                          "and each frame's time and gap; it ends {:.1f} mm from the target",
                          p.index, fmt::join(times, ", "), 1e3 * gaps.back().get<double>()) +
              setting;
  f.png = mj::encode_png(strip);
  f.width = strip.width;
  f.height = strip.height;
  nlohmann::json& e = run.add_entry(f, camera, frame_points.back());
  e["frames_s"] = times;
  e["frame_size"] = {kStripFrameWidth, kStripFrameHeight};
  e["frame_points"] = frame_points;
  e["frame_gap_m"] = gaps;
  s.figures.push_back(std::move(f));
  run.render_seconds += seconds_since(t0);
  run.render_cpu_seconds += process_cpu_seconds() - cpu0;
}

// "Where the agreement stops": the worst floor-contact pose and the worst free-space pose, each
// with the commanded IK solution as the ghost and the arm after the physics solid, and the
// filmstrip of the worst floor-contact settle.
std::string figure_setting(const experiments::LessonSetting& s, uint64_t seed);

void settle_pictures(Run& run, Section& s, const experiments::SettleResult& r, uint64_t seed) {
  // Each picture's legend names the setting that commanded it, as the section's header does.
  const std::string setting = " (" + figure_setting(s.setting, seed) + ")";
  using experiments::PoseGroup;
  auto worst = [&r](PoseGroup g) {
    int k = -1;
    for (size_t i = 0; i < r.poses.size(); ++i)
      if (r.poses[i].group == g && !r.poses[i].q_end.empty() && (k < 0 || r.poses[i].gap_m > r.poses[k].gap_m))
        k = static_cast<int>(i);
    return k;
  };
  const int contact = worst(PoseGroup::kFloor), free = worst(PoseGroup::kFree);
  const std::string contact_gap = contact >= 0 ? fmt::format("{:.1f} mm", 1e3 * r.poses[contact].gap_m) : "none";
  const std::string free_gap = free >= 0 ? fmt::format("{:.2f} mm", 1e3 * r.poses[free].gap_m) : "none";
  const mj::Arm& arm = run.the_arm();
  auto config = [&](const experiments::PoseRecord& p) {
    mj::RenderConfig c;
    c.q = p.q_end;
    c.ghost = p.q_cmd;
    c.within_limits = false;  // contact may push a settled joint a hair past its limit
    c.width = Run::kPictureWidth;
    c.height = Run::kPictureHeight;
    c.camera = mj::plane_camera(arm.model.get(), arm.chain, {p.q_end, p.q_cmd}, {p.target}, Run::kPictureWidth,
                                Run::kPictureHeight, mj::floor_height(arm.model.get(), c.floor));
    add_target(c, arm, p.target, true);
    return c;
  };
  if (contact >= 0)
    s.figures.push_back(run.picture(
        "settle-contact.png",
        fmt::format("The worst floor-contact pose (target {}), seen square to the arm's plane with the floor edge-on: "
                    "the commanded IK solution as the translucent ghost, reaching into the floor; the arm after {:g} s "
                    "of physics solid, stopped by the floor {} from the target (the marker, and the rod to the tool). "
                    "In free space the worst gap is {}",
                    contact, r.seconds, contact_gap, free_gap) +
            setting,
        config(r.poses[contact]), r.poses[contact].target));
  if (free >= 0)
    s.figures.push_back(run.picture(
        "settle-free.png",
        fmt::format("The worst free-space pose (target {}): ghost and solid arm coincide, {} apart at the tool "
                    "(the servo's sag under gravity), against {} in floor contact",
                    free, free_gap, contact_gap) +
            setting,
        config(r.poses[free]), r.poses[free].target));
  if (contact >= 0) contact_strip(run, s, r, r.poses[contact], setting);
}

std::vector<double> group_gaps(const experiments::SettleResult& r, experiments::PoseGroup g) {
  std::vector<double> out;
  for (const auto& p : r.poses)
    if (p.group == g) out.push_back(p.gap_m);
  return out;
}

std::vector<int> solved_iterations(const experiments::IkBatchResult& r) {
  std::vector<int> out;
  for (size_t k = 0; k < r.iterations.size() && k < r.status.size(); ++k)
    if (r.status[k] == IkStatus::kSolved) out.push_back(r.iterations[k]);
  return out;
}

std::string ik_iterations_figure(const LessonResult& r) {
  svg::Histogram h;
  h.title = "IK iterations per solved target";
  h.x_title = "iterations (summed over restarts)";
  h.y_title = "targets";
  svg::HistSeries a, b;
  a.name = "armkin default";
  a.values = solved_iterations(r.ik);
  a.color = "#0072B2";
  b.name = "dls (the lesson's)";
  b.values = solved_iterations(r.ik_dls);
  b.color = "#D55E00";
  h.series = {a, b};
  h.overflow_at = 40;  // the restarts of the damped solver make a long, thin tail
  return svg::histogram(h);
}

// A figure's legend line for its section's setting: the solver and start of the commanded
// solutions, and the one draw the figure shows.
std::string figure_setting(const experiments::LessonSetting& s, uint64_t seed) {
  std::string out = "method " + s.method + ", start " + s.start;
  if (s.gravity_comp && *s.gravity_comp) out += ", gravity_comp on";
  return out + ", seed " + std::to_string(seed);
}

// An unstable gain (the section's row says so: its poses do not settle) is no gap on the line: its
// medians are drawn apart, grey markers only.
std::string kp_figure(const experiments::KpSweepResult& r, const std::vector<Row>& rows, const std::string& setting) {
  auto stable = [&rows](double kp) {
    for (const auto& row : rows)
      if (row.stable && std::abs(row.kp - kp) < 1e-9) return *row.stable;
    return true;
  };
  svg::LineChart c;
  c.title = "Settle gap against servo gain (" + setting + ")";
  c.x = axis("servo gain kp (N m/rad)", true);
  c.y = axis("gap between target and settled tip (m)", true);
  svg::Series fm = series("free space, median", "#0072B2"), fw = series("free space, worst", "#0072B2", true),
              cm = series("floor contact, median", "#D55E00"), cw = series("floor contact, worst", "#D55E00", true);
  svg::Series unstable = series("unstable gain: medians of poses that did not settle either", "#8c959f");
  unstable.line = false;
  for (const auto& row : r.rows) {
    if (!stable(row.kp)) {
      for (double v : {row.free.poses ? row.free.median_gap_m : NAN, row.contact.poses ? row.contact.median_gap_m : NAN})
        unstable.x.push_back(row.kp), unstable.y.push_back(v);
      continue;
    }
    auto add = [&](svg::Series& se, double v) { se.x.push_back(row.kp), se.y.push_back(v); };
    add(fm, row.free.poses ? row.free.median_gap_m : NAN);
    add(fw, row.free.poses ? row.free.worst_gap_m : NAN);
    add(cm, row.contact.poses ? row.contact.median_gap_m : NAN);
    add(cw, row.contact.poses ? row.contact.worst_gap_m : NAN);
  }
  c.series = {fm, fw, cm, cw};
  if (!unstable.x.empty()) c.series.push_back(unstable);
  c.vlines = {{experiments::lesson_figure(LessonFigureId::kKpModel).value, "model's kp"}};
  return svg::line_chart(c);
}

std::string settle_gaps_figure(const LessonResult& r, const experiments::LessonSetting& setting) {
  using experiments::PoseGroup;
  svg::StripChart c;
  c.title = "Settle gaps (" + figure_setting(setting, r.seed) + ")";
  c.y = axis("gap between target and settled tip (m)", true);
  c.x_title = "pose group, after 2 s of physics";
  c.groups = {group("free (dls, at solution)", group_gaps(r.settle, PoseGroup::kFree), "#0072B2"),
              group("floor (dls, at solution)", group_gaps(r.settle, PoseGroup::kFloor), "#D55E00"),
              group("free, gravity comp.", group_gaps(r.settle_gravity_comp, PoseGroup::kFree), "#56B4E9"),
              group("floor, gravity comp.", group_gaps(r.settle_gravity_comp, PoseGroup::kFloor), "#E69F00")};
  return svg::strip_chart(c);
}

std::string ladder_figure(const std::vector<Row>& ladder) {
  svg::BarChart c;
  c.title = "The error ladder: ours beside the lesson's";
  c.value = axis("gap (m; m/rad for the Jacobian)", true, 1e-17, 1);
  c.width = 900;
  svg::BarSeries lesson_bars{"lesson", {}, "#9aa4ad"}, ours{"armkin", {}, "#0072B2"};
  std::vector<std::string> lesson_labels, our_labels;
  for (const auto& r : ladder) {
    c.categories.push_back(r.quantity);
    lesson_bars.values.push_back(r.figure);
    ours.values.push_back(r.value);
    lesson_labels.push_back(r.lesson);
    our_labels.push_back(std::isfinite(r.value) ? r.ours : "");
  }
  c.series = {lesson_bars, ours};
  c.bar_labels = {lesson_labels, our_labels};
  return svg::bar_chart(c);
}

// Each experiment's own table (as `armkin <command>` prints it) and its figures; their JSON is
// experiments::to_json(LessonResult)'s.
void add_experiment(Section& s, const LessonResult& r, const ReportOptions& o, Run& run) {
  fmt::memory_buffer table;
  const std::string& c = s.command;
  // The experiments whose table takes no options.
  const auto plain = [&](const auto& result) { print_table(result, table); };
  if (c == "fk-diff") {
    print_table(r.fk, table, false);
  } else if (c == "break") {
    plain(r.broken);
  } else if (c == "eps-sweep") {
    plain(r.eps);
    s.figures.push_back(make_figure("eps-valley.svg",
                                    "Worst disagreement with mj_jacSite against the step, log-log; the dashed "
                                    "grey line is the lesson's forward column",
                                    eps_figure(r.eps)));
  } else if (c == "jacobian-diff") {
    plain(r.jacobian);
  } else if (c == "rank") {
    plain(r.rank);
  } else if (c == "ik") {
    print_table(r.ik, table);
  } else if (c == "ik --method dls") {
    print_table(r.ik_dls, table);
    s.figures.push_back(make_figure("ik-iterations.svg",
                                    "How many iterations each solved target took, armkin's default solver "
                                    "against the lesson's damped least squares, on the same targets",
                                    ik_iterations_figure(r)));
  } else if (c == "ik --usable") {
    print_table(r.ik_usable, table);
    if (run.can_render()) below_floor_picture(run, s, r.ik_usable);
  } else if (c == "workspace") {
    print_table(r.workspace, table, o.timing);
    s.figures.push_back(make_figure("workspace-top.svg",
                                    "Top view: tool-point samples per cell (log scale), usable cells outlined, "
                                    "the base and the IK targets",
                                    svg::workspace_top(r.workspace)));
    s.figures.push_back(make_figure("workspace-side.svg",
                                    "Side view: the floor cuts the reachable volume; targets below it (red) "
                                    "have no usable solution",
                                    svg::workspace_side(r.workspace)));
  } else if (c == "settle") {
    plain(r.settle);
    if (run.can_render()) settle_pictures(run, s, r.settle, r.seed);
  } else if (c == "kp-sweep") {
    plain(r.kp_sweep);
    s.figures.push_back(make_figure("kp-sweep.svg",
                                    "Free-space and floor-contact gaps, median and worst, against kp (log-log)",
                                    kp_figure(r.kp_sweep, s.rows, figure_setting(s.setting, r.seed))));
  } else if (c == "settle --gravity-comp") {
    plain(r.settle_gravity_comp);
    s.figures.push_back(make_figure("settle-gaps.svg",
                                    "Gap per pose on a log scale, with the quartiles and the median beside each "
                                    "group; without and with gravity compensation",
                                    settle_gaps_figure(r, s.setting)));
  }
  s.terminal = fmt::to_string(table);
}

}  // namespace

Built build_report(const LessonResult& r, const ReportOptions& options) {
  Built b;
  Run run;
  run.model = r.model;
  run.render = options.render;
  b.report.model = r.model;
  b.report.mujoco_version = r.mujoco_version;
  b.report.seed = r.seed;
  b.report.quick = r.quick;
  b.report.seeds = r.seeds;
  b.report.ladder = r.ladder;
  for (const auto& ls : r.sections) {
    Section s;
    static_cast<experiments::LessonSection&>(s) = ls;
    if (s.available) add_experiment(s, r, options, run);
    b.report.sections.push_back(std::move(s));
  }
  b.report.overview.push_back(make_figure("ladder.svg",
                                          "Each kind of error on one log scale, from rounding in the geometry to "
                                          "contact; grey bars are the lesson's figures, blue ours",
                                          ladder_figure(r.ladder)));
  b.results = experiments::to_json(r, options.timing);
  b.results["pictures"] = run.pictures;
  if (!options.render)
    b.results["pictures_note"] = experiments::kPicturesLeftOut;
  else if (!mj::renderer_available())
    b.results["pictures_note"] = mj::renderer_missing();
  b.pictures = run.files;
  b.render_seconds = run.render_seconds;
  b.render_cpu_seconds = run.render_cpu_seconds;
  return b;
}

// ---- writing the report ---------------------------------------------------------------------
// Each file is written atomically (write_output_file), results.json last (and an older
// results.json removed first), so that a run stopped at any point never leaves a report that
// looks complete.

// Every file the report may write, checked before the run; write_report writes no other.
constexpr const char* kReportFiles[] = {
    "ladder.svg",      "eps-valley.svg", "ik-iterations.svg",      "workspace-top.svg", "workspace-side.svg",
    "kp-sweep.svg",    "settle-gaps.svg", "usable-below-floor.png", "settle-contact.png", "settle-free.png",
    "settle-contact-strip.png",
    "report.html",     "report.md",      "results.json"};

fs::path prepare_report_dir(const std::string& out, const std::vector<InputFile>& inputs) {
  const fs::path dir = as_param([&] { return prepare_out_dir("{out}"_marks, out); });
  for (const char* file : kReportFiles) as_param([&] { check_output_target(dir / file, "{out}"_marks, inputs); });
  std::error_code ec;
  fs::remove(dir / "results.json", ec);
  return dir;
}

void write_report(const fs::path& dir, const Built& built, const nlohmann::json& results,
                  const std::vector<InputFile>& inputs) {
  const Report& report = built.report;
  auto write = [&](const std::string& file, const std::string& bytes) {
    if (std::find(std::begin(kReportFiles), std::end(kReportFiles), file) == std::end(kReportFiles))
      throw std::logic_error("report file " + file + " is not in kReportFiles");
    as_param([&] { write_output_file(dir / file, bytes, "{out}"_marks, inputs); });
  };
  for (const auto& f : report.overview) write(f.file, svg::as_file(f.svg));
  for (const auto& s : report.sections)
    for (const auto& f : s.figures) write(f.file, f.is_picture() ? f.png : svg::as_file(f.svg));
  write("report.html", render_html(report));
  write("report.md", render_markdown(report));
  write("results.json", results.dump(2) + "\n");
}

namespace {
double hundredths(double s) { return std::round(s * 100) / 100; }
}  // namespace

LessonRun run_lesson_report(const LessonConfig& config) {
  const std::string model = config.model.empty() ? mj::default_model_path() : config.model;
  const std::vector<InputFile> inputs = as_param([&] { return model_input_files("{model}"_marks, model); });
  LessonRun out;
  out.dir = prepare_report_dir(config.out, inputs);
  const auto t0 = Clock::now();
  out.lesson = run_lesson(config);
  out.built = build_report(out.lesson, {config.render, config.timing});
  Report& report = out.built.report;
  report.total_seconds = seconds_since(t0);
  out.results = out.built.results;
  if (config.timing) {
    nlohmann::json seconds = nlohmann::json::object();
    for (const auto& s : report.sections) seconds[s.command] = hundredths(s.seconds);
    out.results["seconds"] = seconds;
    out.results["total_seconds"] = hundredths(report.total_seconds);
    out.results["seeds_seconds"] = hundredths(out.lesson.seeds_seconds);
    out.results["render_seconds"] = hundredths(out.built.render_seconds);
    out.results["cpu_seconds"] = hundredths(process_cpu_seconds());
    out.results["render_cpu_seconds"] = hundredths(out.built.render_cpu_seconds);
  }
  write_report(out.dir, out.built, out.results, inputs);
  return out;
}

}  // namespace armkin::experiments::lesson
