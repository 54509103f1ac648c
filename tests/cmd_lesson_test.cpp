// `armkin lesson`: one --quick run into a fresh directory, then its results.json, its SVG figures,
// its report pages (opened in headless Chromium when installed), and bad --out values.
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <cmath>
#include <map>
#include <set>

#include "armkin/mujoco/png.hpp"
#include "armkin/mujoco/render.hpp"
#include "cli_helpers.hpp"
#include "mujoco_fixture.hpp"
#include "require.hpp"
#include "svg_extent.hpp"
#include "xml_check.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using armkin::test::run_armkin;
using armkin::test::RunResult;
using armkin::test::slurp;

// Every experiment of the lesson, under its key in results.json, and the subcommand it needs.
const std::vector<std::pair<std::string, std::string>> kExperiments = {
    {"fk-diff", "fk-diff"}, {"break", "break"},      {"eps-sweep", "eps-sweep"},
    {"jacobian-diff", "jacobian-diff"}, {"rank", "rank"}, {"ik", "ik"},
    {"ik --method dls", "ik"}, {"ik --usable", "ik"}, {"settle", "settle"},
    {"kp-sweep", "kp-sweep"}, {"settle --gravity-comp", "settle"}, {"workspace", "workspace"}};

// ctest runs every TEST in its own process, so one test makes the (few seconds) quick run and
// checks all of its outputs in turn.
fs::path dir;
RunResult run;

bool has_command(const std::string& name) {
  static const std::string help = run_armkin("--help").out;
  return help.find("\n  " + name + " ") != std::string::npos;
}

void QuickRunSucceedsQuietlyWhenStderrIsNotATerminal() {
  EXPECT_EQ(run.err, "") << "no progress bar when stderr is a file";
}

void ResultsJsonCarriesEveryExperimentThisBuildHas() {
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = nlohmann::json::parse(slurp(dir / "results.json"));
  EXPECT_EQ(run.json(), j) << "--json prints results.json";
  EXPECT_EQ(j.at("command"), "lesson");
  EXPECT_EQ(j.at("seed"), 1);
  EXPECT_EQ(j.at("quick"), true);
  EXPECT_NE(j.at("model").get<std::string>().find("so101"), std::string::npos);
  EXPECT_FALSE(j.at("mujoco_version").get<std::string>().empty());
  const auto& ex = j.at("experiments");
  const auto& missing = j.at("not_in_this_build");
  for (const auto& [key, command] : kExperiments) {
    SCOPED_TRACE(key);
    if (has_command(command)) {
      ASSERT_TRUE(ex.contains(key)) << "armkin has '" << command << "', so the lesson must run it";
      EXPECT_TRUE(ex.at(key).is_object());
    } else {
      EXPECT_NE(std::find(missing.begin(), missing.end(), key), missing.end());
    }
  }
  // The figures themselves: the geometry agrees to rounding, a swapped offset moves the tip by cm.
  EXPECT_LE(ex.at("fk-diff").at("worst_position_m").get<double>(), 1e-15);
  EXPECT_EQ(ex.at("fk-diff").at("poses"), 200);
  EXPECT_GT(ex.at("break").at("median_m").get<double>(), 0.01);
  if (ex.contains("eps-sweep")) {
    const double bottom = ex.at("eps-sweep").at("valley").at("forward").at("eps").get<double>();
    EXPECT_GE(bottom, 1e-9);
    EXPECT_LE(bottom, 1e-7);
  }
  if (ex.contains("settle")) {
    const double free_median = ex.at("settle").at("free").at("median_gap_m").get<double>();
    EXPECT_GT(free_median, 0.05e-3);
    EXPECT_LT(free_median, 1e-3);
    // The comparison row uses the setting closest to the lesson (docs/physics.md).
    EXPECT_EQ(ex.at("settle").at("method"), "dls");
    EXPECT_EQ(ex.at("settle").at("start"), "solution");
  }
  // The numbers typed from the XML give the same answer.
  ASSERT_TRUE(ex.contains("fk-diff --offsets-from text"));
  EXPECT_EQ(ex.at("fk-diff --offsets-from text").at("offsets_from"), "text");
  EXPECT_LE(ex.at("fk-diff --offsets-from text").at("worst_position_m").get<double>(), 1e-15);
  ASSERT_TRUE(j.at("ladder").is_array());
  EXPECT_EQ(j.at("ladder").size(), 6u);
}

// The sections: the ids, each row's verdict from the lesson's figure, our spread and the
// rule (recomputed here from the JSON alone), one setting for the sections that command solutions.
void SectionsCarryTheVerdictsAndTheirSettings() {
  ASSERT_EQ(run.code, 0) << run.err;
  const auto j = run.json();
  EXPECT_EQ(j.at("seeds"), 3);  // --quick's
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& s : j.at("sections")) by_id[s.at("id").get<std::string>()] = s;
  for (const char* id : {"fk_diff", "break", "eps_sweep", "jacobian_diff", "rank", "ik", "ik_dls", "ik_usable",
                         "workspace", "settle", "kp_sweep", "gravity_comp"})
    EXPECT_TRUE(by_id.count(id) || !has_command("settle")) << id;
  int spreads = 0;
  for (const auto& [id, s] : by_id) {
    for (const auto& r : s.at("rows")) {
      SCOPED_TRACE(id + ": " + r.at("quantity").get<std::string>());
      for (const char* key : {"quantity", "lesson", "ours", "spread", "verdict", "why"}) EXPECT_TRUE(r.contains(key)) << key;
      const auto& v = r.at("verdict");
      if (!r.at("spread").is_null()) {
        ++spreads;
        const auto& sp = r.at("spread");
        EXPECT_LE(sp.at("p10").get<double>(), sp.at("median").get<double>());
        EXPECT_LE(sp.at("median").get<double>(), sp.at("p90").get<double>());
        const auto& l = sp.at("lesson");
        if (v == "differs by design") {
          EXPECT_TRUE(r.at("why").is_string());
        } else if (l.is_number()) {
          const double x = l.get<double>();
          const bool within = x >= sp.at("p10").get<double>() && x <= sp.at("p90").get<double>();
          EXPECT_EQ(v, within ? "within our spread" : "outside our spread");
        } else if (l.is_object()) {  // a range: within when it meets [p10, p90]
          const double lo = l.at("low").is_null() ? -1e300 : l.at("low").get<double>();
          const double hi = l.at("high").is_null() ? 1e300 : l.at("high").get<double>();
          const bool within = lo <= sp.at("p90").get<double>() && hi >= sp.at("p10").get<double>();
          EXPECT_EQ(v, within ? "within our spread" : "outside our spread");
        } else {
          EXPECT_TRUE(v.is_null());  // no figure of the lesson's: a spread, no verdict
        }
      }
      if (v == "differs by design") {
        EXPECT_TRUE(r.at("why").is_string());
      }
    }
  }
  if (!by_id.count("settle")) return;
  EXPECT_GE(spreads, 10);
  const auto& settle = by_id.at("settle").at("setting");
  for (const char* key : {"method", "start", "kp", "gravity_comp", "seeds"}) EXPECT_TRUE(settle.contains(key)) << key;
  for (const char* id : {"kp_sweep", "gravity_comp"}) {
    EXPECT_EQ(by_id.at(id).at("setting").at("method"), settle.at("method")) << id;
    EXPECT_EQ(by_id.at(id).at("setting").at("start"), settle.at("start")) << id;
  }
  EXPECT_EQ(by_id.at("gravity_comp").at("setting").at("gravity_comp"), true);
  EXPECT_TRUE(by_id.at("ik_dls").at("setting").at("damping_lambda").is_number());
  EXPECT_TRUE(by_id.at("ik_dls").at("setting").at("damping_lambda_note").is_string());
  // Every kp-sweep gain has stable and unsettled_share, and stable follows the quarter rule.
  int gains = 0;
  for (const auto& r : by_id.at("kp_sweep").at("rows")) {
    if (!r.contains("stable")) continue;
    ++gains;
    EXPECT_EQ(r.at("stable").get<bool>(), r.at("unsettled_share").get<double>() <= 0.25);
    if (!r.at("stable").get<bool>()) {
      EXPECT_NE(r.at("ours").get<std::string>().find("unstable (the servo oscillates at the timestep"), std::string::npos);
    }
  }
  EXPECT_EQ(gains, 6);
}

void EverySvgIsWellFormedWithLabelledAxesAndData() {
  ASSERT_EQ(run.code, 0) << run.err;
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".svg") files.insert(e.path().filename().string());
  EXPECT_TRUE(files.count("ladder.svg"));
  if (has_command("eps-sweep")) {
    EXPECT_TRUE(files.count("eps-valley.svg"));
  }
  if (has_command("ik")) {
    EXPECT_TRUE(files.count("ik-iterations.svg"));
  }
  if (has_command("workspace")) {
    EXPECT_TRUE(files.count("workspace-top.svg"));
    EXPECT_TRUE(files.count("workspace-side.svg"));
  }
  if (has_command("settle")) {
    EXPECT_TRUE(files.count("settle-gaps.svg"));
    EXPECT_TRUE(files.count("kp-sweep.svg"));
  }
  for (const auto& f : files) {
    SCOPED_TRACE(f);
    const auto doc = armkin::test::parse_xml(slurp(dir / f));
    ASSERT_TRUE(doc.ok()) << doc.error;
    std::string why;
    EXPECT_TRUE(armkin::test::xmllint_ok((dir / f).string(), &why)) << why;
    // Every label inside the figure's box (issue 40: the ladder's bottom name was cut off).
    std::string outside;
    for (const auto& o : armkin::test::labels_outside(slurp(dir / f))) outside += "\n  " + o;
    EXPECT_TRUE(outside.empty()) << outside;
    const auto titles = doc.with_class("axis-title");
    ASSERT_FALSE(titles.empty());
    for (const auto* t : titles) EXPECT_FALSE(t->text.empty());
    EXPECT_FALSE(doc.with_class("tick").empty() && doc.with_class("category").empty());
    // Data: marks inside the data group.
    int marks = 0;
    for (size_t i = 0; i < doc.elements.size(); ++i) {
      const auto& g = doc.elements[i];
      if (g.name != "g" || !g.attrs.count("class") || g.attrs.at("class") != "data") continue;
      for (size_t k = i + 1; k < doc.elements.size() && doc.elements[k].depth > g.depth; ++k)
        marks += doc.elements[k].name == "circle" || doc.elements[k].name == "rect" || doc.elements[k].name == "path";
    }
    EXPECT_GE(marks, 4);
  }
}

// Issue 40's acceptance for the pictures: in the worst floor-contact picture the target and the
// settled tool are at least a tenth of the width apart, both inside; in the below-floor picture
// the target is at least 5 % of the height below its floor point; the filmstrip has at least 5
// frames, is at least 3 times as wide as high, and ends where the settle run ended.
std::map<std::string, nlohmann::json> pictures_of(const nlohmann::json& results) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& p : results.at("pictures")) out[p.at("file").get<std::string>()] = p;
  return out;
}

void PicturesShowTheMoment(const std::map<std::string, nlohmann::json>& pictures, const nlohmann::json& results) {
  auto inside = [](const nlohmann::json& p, const nlohmann::json& xy) {
    ASSERT_TRUE(xy.is_array()) << xy;
    const double x = xy.at(0), y = xy.at(1);
    EXPECT_TRUE(x >= 0 && x < p.at("size").at(0).get<double>() && y >= 0 && y < p.at("size").at(1).get<double>())
        << xy << " outside " << p.at("size");
  };
  if (pictures.count("settle-contact.png")) {
    const auto& p = pictures.at("settle-contact.png");
    const auto& pts = p.at("points");
    inside(p, pts.at("target"));
    inside(p, pts.at("tool"));
    inside(p, pts.at("ghost_tool"));
    const double dx = pts.at("target").at(0).get<double>() - pts.at("tool").at(0).get<double>();
    const double dy = pts.at("target").at(1).get<double>() - pts.at("tool").at(1).get<double>();
    EXPECT_GE(std::hypot(dx, dy), 0.1 * p.at("size").at(0).get<double>()) << pts;
  }
  if (pictures.count("usable-below-floor.png")) {
    const auto& p = pictures.at("usable-below-floor.png");
    const auto& pts = p.at("points");
    inside(p, pts.at("target"));
    inside(p, pts.at("target_floor"));
    EXPECT_GE(pts.at("target").at(1).get<double>() - pts.at("target_floor").at(1).get<double>(),
              0.05 * p.at("size").at(1).get<double>())
        << pts;
  }
  if (pictures.count("settle-contact-strip.png")) {
    const auto& p = pictures.at("settle-contact-strip.png");
    const auto& frames = p.at("frames_s");
    EXPECT_GE(frames.size(), 5u);
    EXPECT_EQ(frames.front().get<double>(), 0.0);
    EXPECT_GE(p.at("size").at(0).get<double>(), 3 * p.at("size").at(1).get<double>());
    EXPECT_EQ(p.at("frame_points").size(), frames.size());
    ASSERT_EQ(p.at("frame_gap_m").size(), frames.size());
    // The last frame is the settled pose of the worst floor-contact settle: the same gap, to the
    // rounding of FK against MuJoCo's site position.
    const auto& settle = results.at("experiments").at("settle");
    EXPECT_NEAR(p.at("frame_gap_m").back().get<double>(), settle.at("contact").at("worst_gap_m").get<double>(), 1e-12);
    EXPECT_EQ(frames.back().get<double>(), settle.at("seconds").get<double>());
  }
}

void ReportPagesAreSelfContainedAndCarryEveryFigure() {
  ASSERT_EQ(run.code, 0) << run.err;
  const std::string html = slurp(dir / "report.html");
  const std::string md = slurp(dir / "report.md");
  ASSERT_FALSE(html.empty());
  EXPECT_NE(md.find("offsets typed from the XML"), std::string::npos);
  EXPECT_NE(html.find("offsets typed from the XML"), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  // Nothing to fetch: no scripts, links or external images; the only URL is the SVG namespace, and
  // the only images are the PNG pictures beside the page, by relative path.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find(" href="), std::string::npos);
  for (size_t at = html.find(" src="); at != std::string::npos; at = html.find(" src=", at + 1)) {
    const size_t end = html.find('"', at + 6);
    ASSERT_NE(end, std::string::npos);
    const std::string file = html.substr(at + 6, end - at - 6);
    EXPECT_EQ(file.find('/'), std::string::npos) << file;
    EXPECT_EQ(fs::path(file).extension(), ".png") << file;
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  }
  // The pictures of the arm (MuJoCo's renderer): listed in results.json with their caption,
  // camera, named points and size, which is the PNG's; referenced by both pages.
  const auto results = nlohmann::json::parse(slurp(dir / "results.json"));
  if (armkin::mj::renderer_available()) {
    std::map<std::string, nlohmann::json> pictures;
    for (const auto& p : results.at("pictures")) {
      for (const char* key : {"file", "caption", "camera", "points", "size"}) EXPECT_TRUE(p.contains(key)) << key << " in " << p;
      pictures[p.at("file").get<std::string>()] = p;
    }
    if (has_command("settle")) {
      EXPECT_TRUE(pictures.count("settle-contact.png"));
      EXPECT_TRUE(pictures.count("settle-free.png"));
      EXPECT_TRUE(pictures.count("settle-contact-strip.png"));
    }
    if (has_command("ik")) {
      EXPECT_TRUE(pictures.count("usable-below-floor.png"));
    }
    for (const auto& [f, p] : pictures) {
      SCOPED_TRACE(f);
      const auto img = armkin::mj::decode_png(slurp(dir / f));
      EXPECT_EQ(img.width, p.at("size").at(0).get<int>());
      EXPECT_EQ(img.height, p.at("size").at(1).get<int>());
      if (f != "settle-contact-strip.png") {
        EXPECT_EQ(img.width, 640);
        EXPECT_EQ(img.height, 480);
      }
      for (const char* key : {"azimuth_deg", "elevation_deg", "distance_m", "lookat_m"})
        EXPECT_TRUE(p.at("camera").contains(key)) << key;
      EXPECT_NE(html.find("<img src=\"" + f + "\""), std::string::npos);
      EXPECT_NE(md.find("](" + f + ")"), std::string::npos);
    }
    PicturesShowTheMoment(pictures, results);
  } else {
    EXPECT_TRUE(results.at("pictures").empty());
    EXPECT_NE(results.at("pictures_note").get<std::string>().find("OSMesa"), std::string::npos);
  }
  size_t pos = 0;
  while ((pos = html.find("http", pos)) != std::string::npos) {
    EXPECT_EQ(html.compare(pos, 26, "http://www.w3.org/2000/svg"), 0) << html.substr(pos, 60);
    ++pos;
  }
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".svg") continue;
    const std::string name = e.path().filename().string();
    EXPECT_NE(html.find("(" + name + ")"), std::string::npos) << name << " inline in report.html";
    EXPECT_NE(md.find("](" + name + ")"), std::string::npos) << name << " referenced by report.md";
  }
  for (const auto& [key, command] : kExperiments) {
    EXPECT_NE(html.find("armkin " + key + "</code>"), std::string::npos) << key;
    EXPECT_NE(md.find("`armkin " + key + "`"), std::string::npos) << key;
  }
  EXPECT_NE(html.find("The error ladder"), std::string::npos);
  EXPECT_NE(html.find("@media print"), std::string::npos);
}

// ---- the screenshot: a minimal PNG reader over the system's zlib ----------------------------

using UncompressFn = int (*)(unsigned char*, unsigned long*, const unsigned char*, unsigned long);

UncompressFn zlib_uncompress() {
  static void* lib = dlopen("libz.so.1", RTLD_NOW);
  return lib ? reinterpret_cast<UncompressFn>(dlsym(lib, "uncompress")) : nullptr;
}

uint32_t be32(const unsigned char* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

// Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium writes) into RGBA pixels.
bool decode_png(const std::string& file, int& width, int& height, std::vector<uint32_t>& pixels, std::string& why) {
  const auto* p = reinterpret_cast<const unsigned char*>(file.data());
  if (file.size() < 8 || std::memcmp(p, "\x89PNG\r\n\x1a\n", 8) != 0) return why = "not a PNG", false;
  std::string idat;
  int depth = 0, colour = 0, interlace = 0;
  for (size_t i = 8; i + 12 <= file.size();) {
    const uint32_t len = be32(p + i);
    const std::string type(file.data() + i + 4, 4);
    if (i + 12 + len > file.size()) return why = "truncated chunk", false;
    const unsigned char* d = p + i + 8;
    if (type == "IHDR") {
      width = static_cast<int>(be32(d));
      height = static_cast<int>(be32(d + 4));
      depth = d[8], colour = d[9], interlace = d[12];
    } else if (type == "IDAT") {
      idat.append(reinterpret_cast<const char*>(d), len);
    }
    i += 12 + len;
  }
  if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
    return why = "unsupported PNG layout (depth " + std::to_string(depth) + ", colour " + std::to_string(colour) + ")",
           false;
  const int bpp = colour == 6 ? 4 : 3;
  const size_t stride = static_cast<size_t>(width) * bpp;
  std::vector<unsigned char> raw((stride + 1) * height);
  unsigned long raw_len = raw.size();
  UncompressFn inflate = zlib_uncompress();
  if (!inflate) return why = "libz.so.1 not found", false;
  if (inflate(raw.data(), &raw_len, reinterpret_cast<const unsigned char*>(idat.data()), idat.size()) != 0 ||
      raw_len != raw.size())
    return why = "bad image data", false;
  // Undo the per-row filters (PNG specification, section 9).
  std::vector<unsigned char> img(stride * height), prev(stride, 0);
  for (int y = 0; y < height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* out = &img[y * stride];
    for (size_t x = 0; x < stride; ++x) {
      const int a = x >= size_t(bpp) ? out[x - bpp] : 0, b = prev[x], c = x >= size_t(bpp) ? prev[x - bpp] : 0;
      int v = in[x];
      switch (filter) {
        case 0: break;
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) / 2; break;
        case 4: {
          const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: return why = "bad filter", false;
      }
      out[x] = static_cast<unsigned char>(v);
    }
    std::memcpy(prev.data(), out, stride);
  }
  pixels.resize(static_cast<size_t>(width) * height);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const unsigned char* q = &img[i * bpp];
    pixels[i] = uint32_t(q[0]) << 24 | uint32_t(q[1]) << 16 | uint32_t(q[2]) << 8 | (bpp == 4 ? q[3] : 255);
  }
  return true;
}

// CI and scripts/test.sh install every tool: there a missing Chromium fails the suite instead of
// skipping the screenshot (tests/require.hpp).
std::string missing_tool() {
  if (!fs::exists("/usr/bin/chromium")) return "chromium is not installed (Debian package chromium)";
  if (!zlib_uncompress()) return "libz.so.1 not found, cannot read the screenshot";
  return "";
}

bool html_has_section(const std::string& id) {
  return slurp(dir / "report.html").find("<section id=\"" + id + "\">") != std::string::npos;
}

void ReportRendersInHeadlessChromium() {
  ASSERT_EQ(run.code, 0) << run.err;
  if (const std::string why = missing_tool(); !why.empty()) {
    if (const std::string r = armkin::test::missing_is_failure_because(); !r.empty())
      ADD_FAILURE() << why << " (a failure, not a skip: " << r << ")";
    return;  // elsewhere the test below reports the skip
  }
  const fs::path profile = dir / "chromium-profile";
  const fs::path png = dir / "screenshot.png";
  const std::string cmd =
      "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --user-data-dir='" +
      profile.string() + "' --screenshot='" + png.string() + "' --window-size=1280,2000 'file://" +
      (dir / "report.html").string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  int w = 0, h = 0;
  std::vector<uint32_t> px;
  std::string why;
  ASSERT_TRUE(decode_png(slurp(png), w, h, px, why)) << why;
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 2000);
  std::set<uint32_t> colours(px.begin(), px.end());
  size_t non_white = 0, blue = 0;
  for (uint32_t c : px) {
    non_white += c != 0xffffffffu;
    // The ladder's bars and the headings' rule are the palette's blue, #0072B2.
    const int r = c >> 24, g = (c >> 16) & 255, b = (c >> 8) & 255;
    blue += r < 40 && g > 90 && g < 140 && b > 150 && b < 200;
  }
  EXPECT_GE(colours.size(), 100u) << "a blank or text-only page has few colours";
  EXPECT_GT(non_white, px.size() / 50) << "at least 2 % of the page is drawn";
  EXPECT_GT(blue, 2000u) << "the ladder figure's bars are visible";

  // The workspace maps, under the IK sections, far down the page: a screenshot tall enough for
  // the whole report must show their teal-to-green cells (the heat maps' colour ramp; the other
  // figures give a few thousand such pixels at most, the two maps tens of thousands).
  if (html_has_section("workspace")) {
    const fs::path tall = dir / "screenshot-tall.png";
    const std::string cmd2 =
        "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir='" +
        profile.string() + "' --screenshot='" + tall.string() + "' --window-size=1280,12000 'file://" +
        (dir / "report.html").string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
    ASSERT_TRUE(decode_png(slurp(tall), w, h, px, why)) << why;
    size_t heat = 0;
    for (uint32_t c : px) {
      const int r = c >> 24, g = (c >> 16) & 255, b = (c >> 8) & 255;
      heat += r < 110 && g > 120 && g < 215 && b > 80 && b < 150 && g > r + 50;
    }
    EXPECT_GT(heat, 20000u) << "the workspace heat maps are visible";
  }

  // The pictures of the arm (MuJoCo's renderer, PNG files beside the page): the floor and the sky
  // of MuJoCo's scene are dark, slightly blue greys that no chart of the report uses (its blue is
  // #0072B2, its light blue #56B4E9, the heat maps are green). Three 640 x 480 pictures give about
  // 850 000 such pixels; the page without them a few thousand.
  const auto results = nlohmann::json::parse(slurp(dir / "results.json"));
  if (!results.at("pictures").empty()) {
    const fs::path tall = dir / "screenshot-pictures.png";
    const std::string cmd3 =
        "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir='" +
        profile.string() + "' --screenshot='" + tall.string() + "' --window-size=1280,16000 'file://" +
        (dir / "report.html").string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd3.c_str()), 0) << cmd3;
    ASSERT_TRUE(decode_png(slurp(tall), w, h, px, why)) << why;
    size_t scene = 0;
    for (uint32_t c : px) {
      const int r = c >> 24, g = (c >> 16) & 255, b = (c >> 8) & 255;
      scene += r >= 15 && r <= 80 && g >= r + 10 && g <= r + 45 && b >= g + 15 && b <= g + 50;
    }
    EXPECT_GT(scene, 150000u * results.at("pictures").size()) << "the rendered pictures are shown on the page";
  }
}

TEST(Lesson, QuickRunWritesEveryOutput) {
  dir = armkin::test::test_temp_dir() / "lesson";
  fs::remove_all(dir);
  // --json as well: stdout must then be exactly results.json.
  run = run_armkin("lesson --quick --json --out '" + dir.string() + "'");
  ASSERT_EQ(run.code, 0) << run.err;
  {
    SCOPED_TRACE("quiet");
    QuickRunSucceedsQuietlyWhenStderrIsNotATerminal();
  }
  {
    SCOPED_TRACE("results.json");
    ResultsJsonCarriesEveryExperimentThisBuildHas();
  }
  {
    SCOPED_TRACE("sections");
    SectionsCarryTheVerdictsAndTheirSettings();
  }
  {
    SCOPED_TRACE("svg");
    EverySvgIsWellFormedWithLabelledAxesAndData();
  }
  {
    SCOPED_TRACE("report pages");
    ReportPagesAreSelfContainedAndCarryEveryFigure();
  }
  {
    SCOPED_TRACE("chromium");
    ReportRendersInHeadlessChromium();
  }
  fs::remove_all(dir);
}

// The Menagerie arm's pictures show its meshes (the printed parts' yellow; the lesson's pictures
// load the full model for the physics, whatever the kinematics drops), with the marker in a
// colour the arm does not have, and they pass the same acceptance as the embedded arm's.
TEST(Lesson, TheMenagerieArmsPicturesDrawItsMeshes) {
  if (!armkin::mj::renderer_available()) ARMKIN_MISSING(armkin::mj::renderer_missing());
  ARMKIN_REQUIRE_UPSTREAM_SO101(path);
  const fs::path out = armkin::test::test_temp_dir() / "lesson-menagerie";
  fs::remove_all(out);
  const RunResult r = run_armkin("lesson --quick --json --model '" + path + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto results = r.json();
  const auto pictures = pictures_of(results);
  ASSERT_TRUE(pictures.count("settle-contact.png"));
  const auto img = armkin::mj::decode_png(slurp(out / "settle-contact.png"));
  size_t yellow = 0;
  for (size_t i = 0; i < img.rgb.size(); i += 3) yellow += img.rgb[i] > 150 && img.rgb[i + 1] > 110 && img.rgb[i + 2] < 60;
  EXPECT_GT(yellow, 3000u) << "the meshes are drawn";
  PicturesShowTheMoment(pictures, results);
  fs::remove_all(out);
}

// Makes a skipped screenshot visible in the test report; in CI, a failure (tests/require.hpp).
TEST(Lesson, ChromiumAndZlibArePresentForTheScreenshotCheck) {
  const std::string why = missing_tool();
  if (why.empty()) {  // the tools are there: the PNG reader's zlib must inflate a known stream
    const unsigned char packed[] = {0x78, 0x9c, 0x4b, 0x2c, 0xca, 0xcd, 0xce, 0xcc, 0x03, 0x00, 0x08, 0xbb, 0x02, 0x83};
    unsigned char text[16] = {};
    unsigned long len = sizeof text;
    ASSERT_EQ(zlib_uncompress()(text, &len, packed, sizeof packed), 0);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(text), len), "armkin");
    return;
  }
  ARMKIN_MISSING(why);
}

// ---- bad --out ---------------------------------------------------------------------------------

TEST(LessonBadInput, OutIsAnExistingFile) {
  const fs::path file = armkin::test::test_temp_dir() / "lesson-file";
  std::ofstream(file) << "x";
  armkin::test::expect_bad_input("lesson --quick --out '" + file.string() + "'", "existing file");
  fs::remove(file);
}

TEST(LessonBadInput, OutCannotBeCreated) {
  const fs::path file = armkin::test::test_temp_dir() / "lesson-parent";
  std::ofstream(file) << "x";
  armkin::test::expect_bad_input("lesson --quick --out '" + (file / "report").string() + "'", "cannot be created");
  fs::remove(file);
}

// ---- interrupted runs ---------------------------------------------------------------------------

// Ctrl-C mid-run: the process stops, says on stderr that the report was not written, and leaves
// no results.json (an older one included), so nothing in DIR looks like a complete report.
TEST(LessonInterrupt, SigintLeavesNoCompleteLookingReport) {
  const fs::path dir = armkin::test::test_temp_dir() / "lesson-int";
  fs::create_directories(dir);
  std::ofstream(dir / "results.json") << "{\"from\": \"an older run\"}\n";
  const fs::path err = dir.string() + ".err";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    execl(ARMKIN_BINARY, ARMKIN_BINARY, "lesson", "--quick", "--out", dir.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  usleep(1500 * 1000);  // the quick run takes several seconds: this lands inside it
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) GTEST_SKIP() << "the run finished before the interrupt";
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT);
  EXPECT_FALSE(fs::exists(dir / "results.json"));
  const std::string text = armkin::test::slurp(err);
  EXPECT_NE(text.find("armkin: interrupted: the report in " + dir.string() + " was not written"), std::string::npos)
      << text;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  fs::remove_all(dir);
  fs::remove(err);
}

TEST(LessonBadInput, EmptyOutAndBadSeed) {
  armkin::test::expect_bad_input("lesson --quick --out ''", "--out");
  armkin::test::expect_bad_input("lesson --quick --seed x", "--seed");
  armkin::test::expect_bad_input("lesson --quick --seeds 0", "--seeds");
  armkin::test::expect_bad_input("lesson --quick --seeds 1001", "--seeds");
}

}  // namespace
