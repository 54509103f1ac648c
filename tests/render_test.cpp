// src/mujoco/render.cpp and png.cpp: offscreen pictures by MuJoCo's renderer. Sizes, PNG round
// trips through libpng, determinism, a ghost pose that shows where the arm moved, the upstream
// arm's contact scene, and the tool on a machine without libOSMesa.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "armkin/error.hpp"
#include "armkin/fk.hpp"
#include "armkin/mujoco/model_file.hpp"
#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "temp_dir.hpp"

namespace armkin::test {
namespace {

namespace fs = std::filesystem;

const mj::Arm& embedded() {
  static const mj::Arm arm = mj::load_arm(embedded_so101(), ChainSpec{});
  return arm;
}

// A pose of the embedded SO-101 with the arm stretched out, and one folded back over the base.
const std::vector<double> kOut = {0.3, 0.9, -0.6, 0.4, 0.0};
const std::vector<double> kFolded = {-0.8, -1.2, 1.4, -0.9, 1.0};

mj::RenderConfig config(const std::vector<double>& q, int w = 320, int h = 240) {
  mj::RenderConfig c;
  c.width = w;
  c.height = h;
  c.q = q;
  return c;
}

size_t differing_pixels(const mj::Image& a, const mj::Image& b, int y_from = 0) {
  size_t n = 0;
  for (int y = y_from; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * a.width + x) * 3;
      n += std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) + std::abs(a.rgb[i + 2] - b.rgb[i + 2]) > 24;
    }
  return n;
}

#define ARMKIN_REQUIRE_RENDERER() \
  if (!mj::renderer_available()) ARMKIN_MISSING(mj::renderer_missing())

TEST(Render, PictureHasTheAskedSizeAndDecodesBackThroughLibpng) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{320, 240}, {17, 64}, {640, 480}, {1000, 300}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    const mj::Image img = mj::render(arm.model.get(), arm.chain, config(kOut, w, h));
    ASSERT_EQ(img.width, w);
    ASSERT_EQ(img.height, h);
    ASSERT_EQ(img.rgb.size(), static_cast<size_t>(w) * h * 3);
    const mj::Image back = mj::decode_png(mj::encode_png(img));
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgb, img.rgb) << "PNG is lossless";
  }
}

TEST(Render, APictureLargerThanMuJoCosDefaultOffscreenBufferIsDrawnEverywhere) {
  ARMKIN_REQUIRE_RENDERER();
  // MuJoCo's offscreen buffer defaults to 640 x 480: a picture beyond it must still be drawn to its
  // far corner (the sky at the top right is not black, and the floor at the bottom right is there).
  const mj::Arm& arm = embedded();
  const mj::Image img = mj::render(arm.model.get(), arm.chain, config(kOut, 1000, 700));
  auto px = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * img.width + x) * 3;
    return img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2];
  };
  EXPECT_GT(px(990, 690), 30);
  EXPECT_GT(px(990, 300), 30);
}

TEST(Render, TheSamePoseTwiceGivesTheSameBytes) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  mj::RenderConfig c = config(kOut);
  c.ghost = kFolded;
  c.frames = {"gripperframe"};
  const std::string a = mj::encode_png(mj::render(arm.model.get(), arm.chain, c));
  const std::string b = mj::encode_png(mj::render(arm.model.get(), arm.chain, c));
  EXPECT_TRUE(a == b) << "two fresh renderers";
  // And a renderer kept for several pictures gives the same picture as a fresh one.
  mj::Renderer r(arm.model.get(), arm.chain, 320, 240);
  (void)r.render(config(kFolded));
  EXPECT_TRUE(mj::encode_png(r.render(c)) == a) << "a renderer that drew another picture first";
  EXPECT_TRUE(mj::encode_png(r.render(c)) == a) << "the same renderer twice";
}

TEST(Render, AGhostPoseShowsWhereTheArmMoved) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  const mj::Camera cam = mj::default_camera(arm.model.get(), arm.chain);
  mj::RenderConfig solid = config(kOut);
  solid.camera = cam;
  mj::RenderConfig with_ghost = solid;
  with_ghost.ghost = kFolded;
  const mj::Image a = mj::render(arm.model.get(), arm.chain, solid);
  const mj::Image b = mj::render(arm.model.get(), arm.chain, with_ghost);
  const mj::Image moved = mj::render(arm.model.get(), arm.chain, config(kFolded));
  // The ghost adds pixels where the folded arm is; the solid arm where it is stays drawn.
  const size_t ghost_px = differing_pixels(a, b);
  EXPECT_GT(ghost_px, 500u) << "the translucent ghost is visible";
  EXPECT_GT(differing_pixels(a, moved), 500u) << "two poses differ";
  // The ghost is translucent: where it covers the floor the floor still shows, so the picture is
  // closer to the solid-only one than the moved arm drawn solid.
  EXPECT_LT(ghost_px, differing_pixels(a, moved) * 3);
  // The ghost is drawn where the folded arm is: the picture of the folded arm alone differs from
  // the solid one there too.
  size_t both = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const size_t i = (static_cast<size_t>(y) * a.width + x) * 3;
      auto differs = [&](const mj::Image& u) {
        return std::abs(a.rgb[i] - u.rgb[i]) + std::abs(a.rgb[i + 1] - u.rgb[i + 1]) + std::abs(a.rgb[i + 2] - u.rgb[i + 2]) > 24;
      };
      both += differs(b) && differs(moved);
    }
  EXPECT_GT(both, ghost_px / 2) << "the ghost's pixels are where the moved arm is";
}

TEST(Render, FramesAndDecorationsAreDrawn) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  mj::RenderConfig plain = config(kOut);
  mj::RenderConfig triads = plain;
  triads.frames = {"gripperframe", "shoulder"};
  triads.triad_length_m = 0.1;
  triads.markers.push_back({{0.2, 0.1, 0.0}, 0.02, {1, 1, 0, 1}});
  triads.caption = "armkin";
  const mj::Image a = mj::render(arm.model.get(), arm.chain, plain);
  const mj::Image b = mj::render(arm.model.get(), arm.chain, triads);
  EXPECT_GT(differing_pixels(a, b), 100u);
  // The x axes are red, the y axes green, the z axes blue: each colour appears.
  size_t red = 0, green = 0, blue = 0;
  for (size_t i = 0; i < b.rgb.size(); i += 3) {
    const int r = b.rgb[i], g = b.rgb[i + 1], bl = b.rgb[i + 2];
    red += r > 150 && g < 60 && bl < 60;
    green += g > 120 && r < 80 && bl < 80;
    blue += bl > 200 && r < 80 && g < 120;
  }
  EXPECT_GT(green, 10u);
  EXPECT_GT(blue, 10u);
  EXPECT_GT(red, 10u);
}

TEST(Render, AnInsetIsPastedIntoTheTopRightCorner) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  mj::RenderConfig c = config(kOut, 400, 300);
  const mj::Image plain = mj::render(arm.model.get(), arm.chain, c);
  c.inset = mj::Inset{mj::Camera{90, -10, 0.2, {0.2, 0, 0.1}}, 120, 90};
  const mj::Image img = mj::render(arm.model.get(), arm.chain, c);
  // Its white border, and the rest of the picture untouched.
  const size_t corner = (static_cast<size_t>(0) * 400 + 400 - 1) * 3;
  EXPECT_EQ(img.rgb[corner], 255);
  EXPECT_EQ(img.rgb[corner + 1], 255);
  const size_t below = (static_cast<size_t>(200) * 400 + 100) * 3;
  EXPECT_EQ(img.rgb[below], plain.rgb[below]);
}

TEST(Render, BadConfigurationsAreRefusedNamingTheProblem) {
  const mj::Arm& arm = embedded();
  auto refused = [&](const mj::RenderConfig& c, const std::string& needle) {
    try {
      mj::render(arm.model.get(), arm.chain, c);
      ADD_FAILURE() << "accepted; expected: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused(config({0, 0, 0}), "needs 5 joint values (shoulder_pan, shoulder_lift, elbow_flex, wrist_flex, wrist_roll)");
  refused(config({0, 0, 3, 0, 0}), "joint elbow_flex: 3 is outside its range [-1.69, 1.69] rad");
  refused(config({0, 0, NAN, 0, 0}), "joint elbow_flex: nan is not finite (its range is [-1.69, 1.69] rad)");
  refused(config(kOut, 8, 100), "the width must be from 16 to 4096 pixels, got 8");
  refused(config(kOut, 100, 5000), "the height must be from 16 to 4096 pixels, got 5000");
  mj::RenderConfig frames = config(kOut);
  frames.frames = {"nope"};
  refused(frames, "no site or body 'nope'; sites: baseframe, gripperframe; bodies: world, base");
  mj::RenderConfig ghost = config(kOut);
  ghost.ghost = std::vector<double>{0, 0, 0, 0, 9};
  refused(ghost, "the ghost pose: joint wrist_roll");
  mj::RenderConfig cam = config(kOut);
  cam.camera = mj::Camera{0, 0, -1, {0, 0, 0}};
  refused(cam, "the distance must be > 0");
}

// The bytes only: the file is the one writer's (files_test.cpp).
TEST(Render, PngRoundTripsAndRefusesWhatIsNotAPng) {
  mj::Image img;
  img.width = 16;
  img.height = 16;
  img.rgb.assign(16 * 16 * 3, 100);
  img.rgb[5] = 7;
  EXPECT_EQ(mj::decode_png(mj::encode_png(img)).rgb, img.rgb);
  EXPECT_THROW(mj::decode_png("not a png"), InputError);
  EXPECT_THROW(mj::decode_png(mj::encode_png(img).substr(0, 60)), InputError);
}

// The upstream Menagerie arm (meshes; MuJoCo 3.1.3 or later): its contact scene, the settled arm
// pressed on the floor with the commanded pose through it as the ghost. The ghost must show in
// the floor's part of the picture, below the horizon.
TEST(Render, UpstreamArmGhostShowsBelowTheHorizon) {
  ARMKIN_REQUIRE_RENDERER();
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  const mj::Arm arm = mj::load_arm(path, ChainSpec{}, {mj::ModelUse::kPhysics});
  // Reaching down and forward: the commanded pose puts the gripper through the floor, the
  // settled one rests on it.
  const std::vector<double> commanded = {0.0, 1.2, 0.2, 0.9, 0.0};
  const std::vector<double> settled = {0.0, 0.9, 0.2, 0.9, 0.0};
  mj::RenderConfig c = config(settled, 480, 360);
  c.camera = mj::Camera{160, -12, 0.9, {0.15, 0, 0.1}};
  c.floor_alpha = 0.6f;
  mj::RenderConfig g = c;
  g.ghost = commanded;
  const mj::Image a = mj::render(arm.model.get(), arm.chain, c);
  const mj::Image b = mj::render(arm.model.get(), arm.chain, g);
  // The horizon of a camera tilted 12 degrees down at fovy 45 lies 12/22.5 of the half height
  // above the middle; below it is floor.
  const int horizon = static_cast<int>(360 / 2 * (1 - 12.0 / 22.5));
  EXPECT_GT(differing_pixels(a, b, horizon + 5), 200u);
  // The meshes are drawn: the printed parts' yellow (the embedded arm's boxes are grey and red).
  size_t yellow = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) yellow += a.rgb[i] > 150 && a.rgb[i + 1] > 110 && a.rgb[i + 2] < 60;
  EXPECT_GT(yellow, 500u);
  EXPECT_EQ(mj::encode_png(b), mj::encode_png(mj::render(arm.model.get(), arm.chain, g)));
}

// ---- the lesson's view: the arm's plane square on, the floor edge-on, points in pixels ----------

Vec3 tool_of(const Chain& chain, const std::vector<double>& q) {
  FkWorkspace ws(chain);
  forward_kinematics(chain, q.data(), ws);
  return ws.p_WE;
}

// The centroid of the pixels where the marker colour (pure magenta, lit) shows, and their count.
std::pair<mj::Pixel, size_t> magenta_centroid(const mj::Image& img) {
  double sx = 0, sy = 0;
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = &img.rgb[(static_cast<size_t>(y) * img.width + x) * 3];
      if (p[0] > 110 && p[2] > 110 && p[1] < 70 && std::abs(p[0] - p[2]) < 60) sx += x + 0.5, sy += y + 0.5, ++n;
    }
  return {{n ? sx / n : NAN, n ? sy / n : NAN}, n};
}

// The SO-101 reaching out at pan 0.4 rad (solid), the same further down through the floor (ghost),
// and a target beside them.
const std::vector<double> kReach = {0.4, 0.9, 0.2, 0.9, 0.0};
const std::vector<double> kDown = {0.4, 1.3, 0.2, 0.9, 0.0};
const Vec3 kTarget{0.22, 0.16, -0.04};

TEST(Render, ThePlaneCameraLooksSquareAtTheArmsPlaneWithTheFloorEdgeOn) {
  const mj::Arm& arm = embedded();
  const mj::Camera c = mj::plane_camera(arm.model.get(), arm.chain, {kReach, kDown}, {kTarget}, 640, 480, 0);
  // The SO-101's links stay (within their few mm of side offsets) in the vertical plane the pan
  // angle turns them into, through the pan joint's anchor and the tool: the camera looks across it,
  // square to it within 3 degrees.
  FkWorkspace reach(arm.chain);
  forward_kinematics(arm.chain, kReach.data(), reach);
  const double px = reach.p_WE[0] - reach.anchor_W[0][0], py = reach.p_WE[1] - reach.anchor_W[0][1];
  const double az = c.azimuth_deg * M_PI / 180;
  EXPECT_LT(std::abs(std::cos(az) * px + std::sin(az) * py) / std::hypot(px, py), std::sin(3 * M_PI / 180))
      << c.azimuth_deg;
  // Of the plane's two sides, the one nearer the model's own view.
  EXPECT_GT(std::cos(az - mj::default_camera(arm.model.get(), arm.chain).azimuth_deg * M_PI / 180), 0);
  // The eye is kFloorEyeHeight above the floor: the floor is a line.
  const double eye_z = c.lookat_W[2] - c.distance_m * std::sin(c.elevation_deg * M_PI / 180);
  EXPECT_NEAR(eye_z, mj::kFloorEyeHeight, 1e-9);
  // Every anchor, end frame and point is inside the picture, and the view is not needlessly wide:
  // the extreme points reach at least half way to the edges.
  std::vector<Vec3> pts{kTarget};
  for (const auto& q : {kReach, kDown}) {
    FkWorkspace ws(arm.chain);
    forward_kinematics(arm.chain, q.data(), ws);
    pts.insert(pts.end(), ws.anchor_W.begin(), ws.anchor_W.end());
    pts.push_back(ws.p_WE);
  }
  double widest = 0;
  for (const auto& p : pts) {
    const auto px = mj::project(arm.model.get(), c, 640, 480, p);
    ASSERT_TRUE(px);
    EXPECT_GT((*px)[0], 0);
    EXPECT_LT((*px)[0], 640);
    EXPECT_GT((*px)[1], 0);
    EXPECT_LT((*px)[1], 480);
    widest = std::max({widest, std::abs((*px)[0] - 320) / 320, std::abs((*px)[1] - 240) / 240});
  }
  EXPECT_GT(widest, 0.5);
  // A point behind the camera has no pixel.
  const Vec3 behind{c.lookat_W[0] - 2 * c.distance_m * std::cos(az), c.lookat_W[1] - 2 * c.distance_m * std::sin(az),
                    c.lookat_W[2]};
  EXPECT_FALSE(mj::project(arm.model.get(), c, 640, 480, behind));
}

TEST(Render, TheMarkerColourIsNoArmGeomsColour) {
  const mj::Arm& arm = embedded();
  const mj::Rgba c = mj::marker_rgba(arm.model.get(), arm.chain);
  // The embedded arm is grey with red gripper pads: the marker is not red, and far from both.
  EXPECT_GT(mj::nearest_arm_colour_distance(arm.model.get(), arm.chain, c), 0.4);
  EXPECT_LT(mj::nearest_arm_colour_distance(arm.model.get(), arm.chain, {0.95f, 0.1f, 0.1f, 1}), 0.2)
      << "the old red marker is the pads' colour";
}

TEST(Render, NoFloorReflectionChangesThePicture) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  mj::RenderConfig a = config(kOut);
  mj::RenderConfig b = a;
  b.floor_reflection = false;
  EXPECT_GT(differing_pixels(mj::render(arm.model.get(), arm.chain, a), mj::render(arm.model.get(), arm.chain, b)), 100u);
}

// render --json's points, checked against the picture: a marker drawn at each named point's world
// position, with the command's own camera, shows centred on the pixel the command gave.
TEST(RenderCommand, NamedPointsAreWhereTheCameraDrawsThem) {
  ARMKIN_REQUIRE_RENDERER();
  const fs::path dir = armkin::test::test_temp_dir() / "render-points";
  fs::create_directories(dir);
  const std::string out = (dir / "arm.png").string();
  auto csv = [](const std::vector<double>& v) {
    std::string s;
    for (double x : v) {
      if (!s.empty()) s += ',';
      s += number_text(x);
    }
    return s;
  };
  const RunResult r = run_armkin("render --pose " + csv(kReach) + " --ghost " + csv(kDown) + " --target " +
                                 csv({kTarget[0], kTarget[1], kTarget[2]}) + " --camera fit --size 480x360 --json --out '" + out + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = r.json();
  const auto& jc = j.at("camera");
  const mj::Camera cam{jc.at("azimuth_deg"), jc.at("elevation_deg"), jc.at("distance_m"),
                       {jc.at("lookat_m").at(0), jc.at("lookat_m").at(1), jc.at("lookat_m").at(2)}};
  const mj::Arm& arm = embedded();
  const mj::Image drawn = mj::decode_png(slurp(out));
  EXPECT_EQ(drawn.width, 480);
  const std::map<std::string, Vec3> world{{"tool", tool_of(arm.chain, kReach)},
                                          {"ghost_tool", tool_of(arm.chain, kDown)},
                                          {"target", kTarget},
                                          {"target_floor", {kTarget[0], kTarget[1], 0}}};
  ASSERT_EQ(j.at("points").size(), world.size()) << j.at("points");
  for (const auto& [name, p_W] : world) {
    SCOPED_TRACE(name);
    const auto& px = j.at("points").at(name);
    ASSERT_TRUE(px.is_array()) << px;
    // The arm folded back over its base, away from every point; the floor invisible, so that the
    // points below it show.
    mj::RenderConfig c = config(kFolded, 480, 360);
    c.camera = cam;
    c.floor_alpha = 0;
    c.floor_reflection = false;
    c.markers.push_back({p_W, 0.008, {1, 0, 1, 1}});
    const auto [at, n] = magenta_centroid(mj::render(arm.model.get(), arm.chain, c));
    EXPECT_GT(n, 30u) << "the marker shows";
    EXPECT_NEAR(at[0], px.at(0).get<double>(), 1.0);
    EXPECT_NEAR(at[1], px.at(1).get<double>(), 1.0);
  }
  // A target that is not three finite numbers is refused in one line.
  const RunResult bad = run_armkin("render --pose 0,0,0,0,0 --target 0,0,nan --out '" + out + "'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err_lines(), 1) << bad.err;
  EXPECT_NE(bad.err.find("--target"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// ---- pictures that would show none of the arm: errors, not pictures ---------------------------

void refused_picture(const mjModel_* m, const Chain& chain, const mj::RenderConfig& c, const std::string& needle) {
  try {
    mj::render(m, chain, c);
    ADD_FAILURE() << "a picture was drawn; expected: " << needle;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_LT(what.size(), 400u) << "no number printed with hundreds of digits: " << what;
  }
}

// One hinge arm along +x at the origin, and (with_wall) an opaque wall at x = 1 between it and a
// camera 2 m out along +x.
std::string wall_xml(bool with_wall) {
  return std::string("<mujoco><compiler angle='radian'/><worldbody>") +
         (with_wall ? "<geom name='wall' type='box' pos='1 0 0.1' size='0.05 2 2' rgba='0.5 0.5 0.5 1'/>" : "") +
         "<body name='l1' pos='0 0 0.1'><joint name='j1' type='hinge' axis='0 0 1' range='-1 1' limited='true'/>"
         "<geom type='capsule' fromto='0 0 0 0.2 0 0' size='0.03'/><site name='tip' pos='0.2 0 0'/></body>"
         "</worldbody></mujoco>";
}

TEST(Render, ACameraThatSeesNoneOfTheArmIsRefused) {
  ARMKIN_REQUIRE_RENDERER();
  const mj::Arm& arm = embedded();
  const std::string none = "the picture would show none of the arm: no pixel of its geoms is in view of the camera";
  // Looking away from the arm: 3 m out along +x, looking further out, and straight down at the
  // floor 2 m beside it.
  mj::RenderConfig away = config(kOut);
  away.camera = mj::Camera{0, 0, 0.5, {3, 0, 0.3}};
  refused_picture(arm.model.get(), arm.chain, away, none);
  away.camera = mj::Camera{0, -90, 0.3, {2, 2, 0}};
  refused_picture(arm.model.get(), arm.chain, away, none);
  // The same camera turned round to the arm draws it.
  mj::RenderConfig back = config(kOut);
  back.camera = mj::Camera{180, -10, 2.5, {0.1, 0, 0.15}};
  EXPECT_NO_THROW(mj::render(arm.model.get(), arm.chain, back));
  // Behind an opaque wall: refused; the same camera without the wall draws the arm.
  for (const bool wall : {false, true}) {
    SCOPED_TRACE(wall ? "with the wall" : "without the wall");
    auto m = load_xml(wall_xml(wall));
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    mj::RenderConfig c = config({0.3});
    c.camera = mj::Camera{180, 0, 2, {0, 0, 0.1}};
    if (wall)
      refused_picture(m.get(), chain, c, none);
    else
      EXPECT_NO_THROW(mj::render(m.get(), chain, c));
  }
}

TEST(Render, TheCamerasDistanceAndLookAtAreBoundedByTheFarClipPlane) {
  const mj::Arm& arm = embedded();
  const double far = mj::camera_reach_m(arm.model.get());
  // 50 x the extent: 20.5 m on MuJoCo 4.2.0, 100 m on 2.2.2 (whose extent counts the floor).
  EXPECT_GT(far, 5.0) << "the bound leaves every useful view";
  EXPECT_LE(far, 100.0);
  const std::string beyond = "the camera: the distance 1e+308 m is beyond what MuJoCo draws; use at most " + number_text(far) + " m";
  mj::RenderConfig c = config(kOut);
  c.camera = mj::Camera{160, -20, 1e308, {0, 0, 0.1}};
  refused_picture(arm.model.get(), arm.chain, c, beyond);
  c.camera = mj::Camera{160, -20, 1.01 * far, {0, 0, 0.1}};
  refused_picture(arm.model.get(), arm.chain, c, "is beyond what MuJoCo draws");
  c.camera = mj::Camera{160, -20, 1, {1e308, 0, 0}};
  refused_picture(arm.model.get(), arm.chain, c, "the camera: the point looked at (1e+308, 0, 0) m is too far from the model's centre");
  c.camera = mj::Camera{160, -20, 1, {0, -2 * far, 0}};
  refused_picture(arm.model.get(), arm.chain, c, "is too far from the model's centre");
  c.inset = mj::Inset{mj::Camera{90, -10, 1e300, {0.2, 0, 0.1}}, 120, 90};
  c.camera.reset();
  refused_picture(arm.model.get(), arm.chain, c, "the inset camera: the distance 1e+300 m");
  // The public check, as the CLI's --camera calls it: no prefix of its own.
  try {
    mj::check_camera(arm.model.get(), mj::Camera{0, 0, 1e308, {0, 0, 0}});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the distance 1e+308 m", 0), 0u) << e.what();
  }
  EXPECT_NO_THROW(mj::check_camera(arm.model.get(), mj::default_camera(arm.model.get(), arm.chain)));
}

TEST(Render, AnArmWithoutAGeomToDrawIsRefusedBeforeDrawing) {
  // No geom at all (the bodies' mass from inertials), and a geom only on the world body.
  for (const std::string& world_geom : {std::string(), std::string("<geom name='floor' type='plane' size='1 1 0.1'/>")}) {
    auto m = load_xml("<mujoco><worldbody>" + world_geom +
                      "<body name='l1' pos='0 0 0.1'><joint name='j1' type='hinge' axis='0 0 1'/>"
                      "<inertial pos='0 0 0' mass='0.1' diaginertia='1e-4 1e-4 1e-4'/><site name='tip' pos='0.2 0 0'/>"
                      "</body></worldbody></mujoco>");
    const Chain chain = extract_chain(mj::kinematic_arrays(m.get()), {"tip", "", {}});
    refused_picture(m.get(), chain, config({0.1}),
                    "the picture would show none of the arm: body 'l1' and the bodies below it carry no geom in the "
                    "drawn groups 0 to 3");
  }
}

// The makers' URDF without its mesh files: every link's geoms are meshes, so the kinematics
// loader drops them all.
TEST(Render, TheMakersUrdfWithoutItsMeshesIsRefused) {
  const std::string urdf = ARMKIN_SOURCE_DIR "/../shared/models/so-arm100/so101_new_calib.urdf";
  if (!fs::exists(urdf)) ARMKIN_MISSING("so-arm100 not present");
  ChainSpec spec;
  spec.body = "gripper_frame_link";
  const mj::Arm arm = mj::load_arm(urdf, spec);
  refused_picture(arm.model.get(), arm.chain, config(std::vector<double>(arm.chain.dof(), 0.0)),
                  "carry no geom in the drawn groups 0 to 3 (a model without geoms, or one whose mesh files were dropped)");
}

// ---- the command ------------------------------------------------------------------------------

TEST(RenderCommand, WritesThePngOfTheAskedSize) {
  ARMKIN_REQUIRE_RENDERER();
  const fs::path dir = armkin::test::test_temp_dir() / "render";
  fs::create_directories(dir);
  const std::string out = (dir / "arm.png").string();
  const RunResult r = run_armkin("render --pose 0.3,0.9,-0.6,0.4,0 --ghost 0,0,0,0,0 --frames gripperframe "
                                 "--size 300x200 --json --out '" + out + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto j = r.json();
  EXPECT_EQ(j.at("width"), 300);
  EXPECT_EQ(j.at("height"), 200);
  const mj::Image img = mj::decode_png(slurp(out));
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 200);
  const std::string first = slurp(out);
  ASSERT_EQ(run_armkin("render --pose 0.3,0.9,-0.6,0.4,0 --ghost 0,0,0,0,0 --frames gripperframe "
                       "--size 300x200 --out '" + out + "'").code, 0);
  EXPECT_EQ(slurp(out), first) << "the same inputs give the same bytes";
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "arm.png");
  fs::remove_all(dir);
}

TEST(RenderCommand, ModelDiffDrawsModelAWithBothToolFrames) {
  ARMKIN_REQUIRE_RENDERER();
  const fs::path out = armkin::test::test_temp_dir() / "model-diff.png";
  const std::string a = embedded_so101();
  const RunResult r = run_armkin("model-diff '" + a + "' '" + a + "' --poses 20 --fit none --json --render '" +
                                 out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NO_THROW(r.json()) << "stdout stays the JSON";
  const mj::Image img = mj::decode_png(slurp(out));
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
  fs::remove(out);
  const RunResult bad = run_armkin("model-diff '" + a + "' '" + a + "' --render /no/such/folder/x.png");
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err_lines(), 1);
  EXPECT_NE(bad.err.find("--render '/no/such/folder/x.png': the folder /no/such/folder does not exist"), std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.out, "");
}

TEST(RenderCommand, APictureOfNothingIsOneLineAndNoFile) {
  ARMKIN_REQUIRE_RENDERER();
  const fs::path dir = armkin::test::test_temp_dir() / "render-nothing";
  fs::create_directories(dir);
  const std::string out = (dir / "x.png").string();
  auto refused = [&](const std::string& args, const std::string& needle, const std::string& flag = "--out") {
    SCOPED_TRACE(args);
    const RunResult r = run_armkin(args + " " + flag + " '" + out + "'");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 400u) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
  };
  refused("render --pose 0,0,0,0,0 --camera 0,-20,1e308,0,0,0.1", "--camera: the distance 1e+308 m is beyond what MuJoCo draws");
  refused("render --pose 0,0,0,0,0 --camera 0,-20,1,0,1e300,0.1", "--camera: the point looked at (0, 1e+300, 0.1) m");
  refused("render --pose 0,0,0,0,0 --camera 0,0,0.5,3,0,0.3", "the picture would show none of the arm");
  const std::string bare = write_temp_xml("<mujoco><worldbody><body name='l1' pos='0 0 0.1'><joint name='j1' "
                                          "type='hinge' axis='0 0 1'/><inertial pos='0 0 0' mass='0.1' "
                                          "diaginertia='1e-4 1e-4 1e-4'/><site name='tip' pos='0.2 0 0'/></body>"
                                          "</worldbody></mujoco>", "bare");
  refused("render --model " + bare + " --site tip --pose 0.2", "carry no geom");
  refused("model-diff " + bare + " " + bare + " --frame-a tip --frame-b tip --poses 5 --fit none",
          "--render: the picture would show none of the arm", "--render");
  fs::remove_all(dir);
}

// Where libOSMesa is not installed (here a mount namespace puts an empty file over every copy the
// loader knows of: root only), the tool still runs. render and model-diff --render refuse in one
// line naming the package, with nothing on stdout and no file; the lesson leaves its pictures out
// with that line as its note.
TEST(RenderCommand, WithoutLibOSMesaTheToolSaysWhatToInstall) {
  if (geteuid() != 0 || std::system("command -v unshare >/dev/null 2>&1") != 0)
    ARMKIN_MISSING("hiding libOSMesa needs root and unshare");
  const fs::path dir = armkin::test::test_temp_dir() / "no-osmesa";
  fs::create_directories(dir);
  std::ofstream(dir / "empty").close();
  std::ofstream(dir / "hide.sh") << "set -e\n"
                                    "for f in $(/sbin/ldconfig -p | awk '/libOSMesa/ {print $NF}'); do\n"
                                    "  mount --bind '" << (dir / "empty").string() << "' \"$(realpath \"$f\")\"\n"
                                    "done\n"
                                    "exec \"$@\"\n";
  const std::string hidden = "unshare -m sh '" + (dir / "hide.sh").string() + "'";
  const std::string out = (dir / "arm.png").string();
  const std::string needle = "install libosmesa6";
  for (const std::string& args : {"render --pose 0,0,0,0,0 --out '" + out + "'",
                                  "render --pose 0.3,0.9,-0.6,0.4,0 --ghost 0,0,0,0,0 --size 300x200 --json --out '" + out + "'",
                                  "model-diff '" + embedded_so101() + "' '" + embedded_so101() + "' --poses 20 --render '" + out + "'"}) {
    SCOPED_TRACE(args);
    const RunResult r = run_armkin(args, hidden);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(out));
  }
  const fs::path report = dir / "report";
  const RunResult lesson = run_armkin("lesson --quick --out '" + report.string() + "'", hidden);
  ASSERT_EQ(lesson.code, 0) << lesson.err;
  const auto results = nlohmann::json::parse(slurp(report / "results.json"));
  EXPECT_TRUE(results.at("pictures").empty());
  EXPECT_NE(results.at("pictures_note").get<std::string>().find(needle), std::string::npos) << results.at("pictures_note");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace armkin::test
