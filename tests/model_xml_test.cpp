// The model-I/O layer's one parse (read_model_file) and its <include> splicer (src/core/model_xml):
// the format from the root element, the directory and the included files; splicing in place and
// in order, relative to the main file's directory, each included file checked before it is
// spliced; one-line refusals for a missing file, a cycle and a file without a <mujoco> root, and
// the loader's words for files that are missing, not XML or neither MJCF nor URDF.
#include "core/model_xml.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "armkin/error.hpp"
#include "temp_dir.hpp"
#include "error_of.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path = armkin::test::test_temp_dir() / "model-xml";
  Dir() { fs::create_directories(path / "sub"); }
  ~Dir() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

std::string names_in_order(const tinyxml2::XMLElement* root) {
  std::string out;
  for (const tinyxml2::XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement())
    out += std::string(e->Name()) + (e->Attribute("name") ? std::string(":") + e->Attribute("name") : "") + " ";
  return out;
}

using test::error_of;

std::string refusal(const Dir& d, const std::string& main) {
  tinyxml2::XMLDocument doc;
  xml::load(doc, (d.path / main).string(), "model");
  return error_of([&] { xml::splice_includes(doc.RootElement(), d.path / main, main); });
}

TEST(ModelXml, SplicesInPlaceRelativeToTheMainFileAndChecksEachFile) {
  Dir d;
  d.write("main.xml", "<mujoco><size name=\"a\"/><include file=\"sub/one.xml\"/><size name=\"d\"/></mujoco>");
  d.write("sub/one.xml", "<mujoco><size name=\"b\"/><include file=\"sub/two.xml\"/></mujoco>");
  d.write("sub/two.xml", "<mujoco><size name=\"c\"/></mujoco>");
  tinyxml2::XMLDocument doc;
  xml::load(doc, (d.path / "main.xml").string(), "model");
  std::vector<std::string> checked;
  xml::splice_includes(doc.RootElement(), d.path / "main.xml", "main.xml",
                       [&](tinyxml2::XMLElement*, const std::string& file) { checked.push_back(file); });
  EXPECT_EQ(names_in_order(doc.RootElement()), "size:a size:b size:c size:d ");
  EXPECT_EQ(checked, (std::vector<std::string>{"sub/one.xml", "sub/two.xml"}));
}

TEST(ModelXml, RefusesMissingCyclicAndRootlessFilesInOneLine) {
  Dir d;
  d.write("missing.xml", "<mujoco><include file=\"nope.xml\"/></mujoco>");
  d.write("self.xml", "<mujoco><include file=\"self.xml\"/></mujoco>");
  d.write("robot.xml", "<mujoco><include file=\"sub/r.xml\"/></mujoco>");
  d.write("sub/r.xml", "<robot/>");
  d.write("nofile.xml", "<mujoco><include/></mujoco>");
  EXPECT_EQ(refusal(d, "missing.xml").rfind("model 'missing.xml' includes 'nope.xml', which was not found (looked for ", 0), 0u);
  EXPECT_EQ(refusal(d, "self.xml"), "model 'self.xml' includes 'self.xml' within itself");
  EXPECT_EQ(refusal(d, "robot.xml"), "included file '" + (d.path / "sub/r.xml").string() + "' has no <mujoco> root element");
  EXPECT_EQ(refusal(d, "nofile.xml"), "model 'nofile.xml': an <include> without a file attribute");
  for (const char* main : {"missing.xml", "self.xml", "robot.xml", "nofile.xml"})
    EXPECT_EQ(refusal(d, main).find('\n'), std::string::npos);
}

std::string read_refusal(const std::string& path) {
  return error_of([&] { read_model_file(path); });
}

TEST(ModelXml, ReadModelFileParsesOnceAndSaysWhatItRead) {
  Dir d;
  d.write("arm.xml", "<mujoco><include file=\"sub/one.xml\"/><worldbody><body name=\"b\"/></worldbody></mujoco>");
  d.write("sub/one.xml", "<mujoco><include file=\"sub/two.xml\"/><size name=\"one\"/></mujoco>");
  d.write("sub/two.xml", "<mujoco><size name=\"two\"/></mujoco>");
  d.write("robot.xml", "<robot name=\"r\"><link name=\"a\"/></robot>");
  d.write("model.urdf", "<mujoco><worldbody/></mujoco>");
  const std::string arm = (d.path / "arm.xml").string();
  const ModelFile mjcf = read_model_file(arm);
  EXPECT_EQ(mjcf.path(), arm);
  EXPECT_EQ(mjcf.format(), ModelFormat::kMjcf);
  EXPECT_EQ(mjcf.dir(), fs::absolute(d.path));
  EXPECT_EQ(mjcf.included(), (std::vector<std::string>{(d.path / "sub/one.xml").string(), (d.path / "sub/two.xml").string()}));
  EXPECT_EQ(names_in_order(xml::document(mjcf).RootElement()), "size:two size:one worldbody ");
  // The root element decides, not the name.
  EXPECT_EQ(read_model_file((d.path / "robot.xml").string()).format(), ModelFormat::kUrdf);
  EXPECT_EQ(read_model_file((d.path / "model.urdf").string()).format(), ModelFormat::kMjcf);
  EXPECT_TRUE(read_model_file((d.path / "robot.xml").string()).included().empty());
  EXPECT_EQ(format_name(ModelFormat::kUrdf), "URDF");
}

TEST(ModelXml, ReadModelFileRefusalsAreTheLoadersLines) {
  Dir d;
  d.write("broken.xml", "<mujoco><worldbody>");
  d.write("broken.urdf", "<robot name=\"r\"><link>");
  d.write("notes.txt", "just text");
  d.write("sdf.xml", "<sdf/>");
  d.write("nan.xml", "<mujoco><worldbody><body name=\"b\" pos=\"0 nan 0\"/></worldbody></mujoco>");
  d.write("inc.xml", "<mujoco>\n<include file=\"sub/inf.xml\"/></mujoco>");
  d.write("sub/inf.xml", "<mujoco>\n<worldbody><site pos=\"inf 0 0\"/></worldbody></mujoco>");
  const auto at = [&](const char* name) { return (d.path / name).string(); };
  EXPECT_EQ(read_refusal(at("none.xml")), "model file '" + at("none.xml") + "' not found");
  EXPECT_EQ(read_refusal(at("sub")), "model file '" + at("sub") + "' is not a regular file: it is a directory");
  EXPECT_EQ(read_refusal(at("broken.xml")).rfind("model '" + at("broken.xml") + "' looks like MJCF but is not well-formed XML (XML_ERROR_", 0), 0u);
  EXPECT_EQ(read_refusal(at("broken.urdf")).rfind("model '" + at("broken.urdf") + "' looks like URDF but is not well-formed XML (", 0), 0u);
  EXPECT_EQ(read_refusal(at("notes.txt")).rfind("model '" + at("notes.txt") + "' is neither MJCF nor URDF: it is not XML (", 0), 0u);
  EXPECT_EQ(read_refusal(at("sdf.xml")),
            "model '" + at("sdf.xml") + "' is neither MJCF nor URDF: its root element is <sdf>, not <mujoco> (MJCF) or <robot> (URDF)");
  EXPECT_EQ(read_refusal(at("nan.xml")), "model '" + at("nan.xml") + "' line 1: body 'b' pos is not finite (\"0 nan 0\", entry 2 is nan); "
                                         "every number in a model file must be finite");
  // An included file is checked before it is spliced: its own line, and its name as written.
  EXPECT_EQ(read_refusal(at("inc.xml")), "model '" + at("inc.xml") + "', included file 'sub/inf.xml' line 2: worldbody site pos is "
                                         "not finite (\"inf 0 0\", entry 1 is inf); every number in a model file must be finite");
}

// A body with a hinge and a sphere: the unit the size tests multiply.
std::string body(const std::string& name, const std::string& inside = "") {
  return "<body name=\"" + name + "\"><joint/><geom size=\"0.01\"/>" + inside + "</body>";
}
std::string worldbody(const std::string& inside) { return "<mujoco><worldbody>" + inside + "</worldbody></mujoco>"; }

// Issue 38, item 2: what the compiled model will hold is bounded in the text, each element counted
// times every replicate count around it; nothing here reaches MuJoCo, so a refusal is immediate.
TEST(ModelXml, ReplicateCountsMultiplyAndAreBounded) {
  Dir d;
  const auto at = [&](const char* name) { return (d.path / name).string(); };
  const auto rep = [](int n, const std::string& inside) {
    return "<replicate count=\"" + std::to_string(n) + "\" offset=\"0.1 0 0\">" + inside + "</replicate>";
  };
  d.write("ten.xml", worldbody(rep(10, body("b"))));
  EXPECT_EQ(read_refusal(at("ten.xml")), "");
  d.write("huge.xml", "<mujoco>\n<worldbody>\n" + rep(10000, body("b")) + "</worldbody></mujoco>");
  EXPECT_EQ(read_refusal(at("huge.xml")), "model '" + at("huge.xml") + "' line 3: <replicate count=\"10000\">: "
                                          "the count must be from 1 to 1000");
  // Nested: 40 x 40 copies, though each count is small.
  d.write("nested.xml", "<mujoco>\n<worldbody>\n" + rep(40, "\n" + rep(40, body("b"))) + "</worldbody></mujoco>");
  EXPECT_EQ(read_refusal(at("nested.xml")), "model '" + at("nested.xml") + "' line 4: <replicate count=\"40\"> inside "
                                            "others makes 1600 copies (the product of the counts); armkin loads at most 1000");
  // 20 x 20 copies of a body with three more inside: 1600 bodies.
  d.write("deep.xml", worldbody(rep(20, rep(20, body("a", body("b", body("c", body("d"))))))));
  const std::string deep = read_refusal(at("deep.xml"));
  EXPECT_EQ(deep.rfind("model '" + at("deep.xml") + "' has 1600 <body> elements (each counted times the <replicate> "
                       "counts around it; over the bound inside <replicate count=\"20\"> line 1); armkin loads at most 1000", 0),
            0u) << deep;
  // A geom-heavy body: 500 copies of 41 elements pass the body bound and not the element bound.
  std::string geoms;
  for (int i = 0; i < 39; ++i) geoms += "<geom size=\"0.01\"/>";
  d.write("geoms.xml", worldbody(rep(500, "<body><joint/>" + geoms + "</body>")));
  const std::string many = read_refusal(at("geoms.xml"));
  EXPECT_NE(many.find("has 20500 elements in <worldbody> (each counted times the <replicate> counts around it"),
            std::string::npos) << many;
  EXPECT_NE(many.find("armkin loads at most 20000"), std::string::npos) << many;
  // A replicate in an included file, around an include, and one that makes nothing (47 s at 100000).
  d.write("sub/part.xml", "<mujoco>\n" + rep(50, body("p")) + "</mujoco>");
  d.write("inc.xml", "<mujoco><worldbody>" + rep(30, "<include file=\"sub/part.xml\"/>") + "</worldbody></mujoco>");
  EXPECT_EQ(read_refusal(at("inc.xml")), "model '" + at("inc.xml") + "' (in an included file): <replicate count=\"50\"> "
                                         "inside others makes 1500 copies (the product of the counts); armkin loads at most 1000");
  d.write("sub/big.xml", "<mujoco>\n<worldbody>\n" + rep(5000, body("p")) + "</worldbody></mujoco>");
  d.write("incbig.xml", "<mujoco><include file=\"sub/big.xml\"/></mujoco>");
  EXPECT_EQ(read_refusal(at("incbig.xml")), "model '" + at("incbig.xml") + "', included file 'sub/big.xml' line 3: "
                                            "<replicate count=\"5000\">: the count must be from 1 to 1000");
  d.write("empty.xml", worldbody("<replicate count=\"100000\"/>"));
  EXPECT_NE(read_refusal(at("empty.xml")).find("the count must be from 1 to 1000"), std::string::npos);
  for (const char* count : {"0", "-3", "1.5", "1e9"}) {
    d.write("odd.xml", worldbody("<replicate count=\"" + std::string(count) + "\">" + body("b") + "</replicate>"));
    EXPECT_NE(read_refusal(at("odd.xml")).find("the count must be from 1 to 1000"), std::string::npos) << count;
  }
  // Without replicate, the old words.
  std::string flat;
  for (int i = 0; i < 1001; ++i) flat += "<body/>";
  d.write("flat.xml", worldbody(flat));
  EXPECT_EQ(read_refusal(at("flat.xml")), "model '" + at("flat.xml") + "' has 1001 <body> elements; armkin loads at most 1000");
}

// A file included twice by a file included twice, 24 levels deep: 2^24 copies before any count.
TEST(ModelXml, IncludesThatDoubleAreBounded) {
  Dir d;
  for (int i = 0; i < 24; ++i)
    d.write("sub/l" + std::to_string(i) + ".xml", "<mujoco><include file=\"sub/l" + std::to_string(i + 1) +
                                                      ".xml\"/><include file=\"sub/l" + std::to_string(i + 1) + ".xml\"/></mujoco>");
  d.write("sub/l24.xml", "<mujoco><size/></mujoco>");
  d.write("main.xml", "<mujoco><include file=\"sub/l0.xml\"/></mujoco>");
  const std::string e = read_refusal((d.path / "main.xml").string());
  EXPECT_EQ(e.rfind("model '" + (d.path / "main.xml").string() + "': its <include>s read more than 1000 files", 0), 0u) << e;
  // Few files, many elements: one file of 30000 sites included four times.
  std::string sites;
  for (int i = 0; i < 30000; ++i) sites += "<site/>";
  d.write("sub/sites.xml", "<mujoco><worldbody>" + sites + "</worldbody></mujoco>");
  d.write("four.xml", "<mujoco><include file=\"sub/sites.xml\"/><include file=\"sub/sites.xml\"/>"
                      "<include file=\"sub/sites.xml\"/><include file=\"sub/sites.xml\"/></mujoco>");
  const std::string four = read_refusal((d.path / "four.xml").string());
  EXPECT_EQ(four, "model '" + (d.path / "four.xml").string() + "': its <include>s copy in more than 100000 elements (the "
                  "last: 'sub/sites.xml'); armkin loads at most that many");
}

TEST(ModelXml, AssetSizesDeformablesAndOtherModelsAreRefused) {
  Dir d;
  const auto refusal_of = [&](const std::string& text) {
    d.write("m.xml", text);
    return read_refusal((d.path / "m.xml").string());
  };
  const auto asset = [](const std::string& a) { return "<mujoco><asset>" + a + "</asset></mujoco>"; };
  EXPECT_NE(refusal_of(asset("<hfield name=\"h\" nrow=\"5000\" ncol=\"5000\" size=\"1 1 1 1\"/>"))
                .find("line 1: <hfield> nrow 5000 x ncol 5000 makes more height samples than armkin loads (16777216)"),
            std::string::npos);
  EXPECT_NE(refusal_of(asset("<texture name=\"t\" type=\"2d\" builtin=\"checker\" width=\"8192\" height=\"4096\"/>"))
                .find("<texture> width 8192 x height 4096 makes more texels than armkin loads"),
            std::string::npos);
  EXPECT_NE(refusal_of(asset("<texture type=\"cube\" builtin=\"flat\" width=\"2000\" height=\"2000\"/>"))
                .find("width 2000 x height 2000 x 6 faces makes more texels"),
            std::string::npos);
  EXPECT_NE(refusal_of(asset("<mesh name=\"m\" builtin=\"supersphere\" params=\"1000 1 1\"/>"))
                .find("<mesh builtin=\"supersphere\"> params \"1000 1 1\": a resolution of 1000 makes too many vertices; "
                      "armkin loads at most 100"),
            std::string::npos);
  EXPECT_NE(refusal_of(asset("<mesh name=\"m\" builtin=\"plate\" params=\"10 5000\"/>")).find("a resolution of 5000"),
            std::string::npos);
  // MuJoCo's usual skybox, a small height field and a builtin mesh load.
  EXPECT_EQ(refusal_of(asset("<mesh name=\"m\" builtin=\"supersphere\" params=\"100 1 1\"/>")), "");
  EXPECT_EQ(refusal_of(asset("<texture type=\"skybox\" builtin=\"gradient\" width=\"512\" height=\"3072\"/>"
                             "<hfield name=\"h\" nrow=\"100\" ncol=\"100\" size=\"1 1 1 1\"/>")),
            "");
  for (const auto& [text, needle] : std::vector<std::pair<std::string, std::string>>{
           {worldbody("<flexcomp type=\"grid\" count=\"100 100 100\" spacing=\"1 1 1\" name=\"f\"/>"),
            "<flexcomp> makes a deformable object of many bodies, which armkin does not load"},
           {worldbody("<body><composite type=\"cable\" count=\"4000 1 1\"/></body>"), "<composite> makes a deformable"},
           {"<mujoco><deformable><flex name=\"f\" dim=\"1\" body=\"world world\" vertex=\"0 0 0 1 0 0\" element=\"0 1\"/>"
            "</deformable></mujoco>",
            "<flex> makes a deformable"},
           {"<mujoco><asset><model name=\"o\" file=\"other.xml\"/></asset></mujoco>", "<model> brings in another model file"},
           {worldbody("<body><attach model=\"o\" body=\"b\" prefix=\"x\"/></body>"), "<attach> brings in another model file"}}) {
    const std::string e = refusal_of(text);
    EXPECT_NE(e.find(needle), std::string::npos) << text << "\n" << e;
    EXPECT_NE(e.find("line 1: "), std::string::npos) << e;
  }
}

// Issue 38, item 3: a range whose lower is not below its upper vanishes under autolimits (the
// joint compiles unlimited); it is refused whatever limited says, in defaults and included files.
TEST(ModelXml, RangesThatVanishAreRefused) {
  Dir d;
  const auto refusal_of = [&](const std::string& text) {
    d.write("m.xml", text);
    return read_refusal((d.path / "m.xml").string());
  };
  const std::string m = "model '" + (d.path / "m.xml").string() + "'";
  EXPECT_EQ(refusal_of(worldbody("\n<body name=\"b\"><joint name=\"j\" range=\"1.69 -1.69\"/></body>")),
            m + " line 2: joint 'j' range \"1.69 -1.69\" has lower 1.69 above upper -1.69; an empty range has no pose "
                "(MuJoCo would drop it in silence, leaving no limit)");
  for (const char* limited : {"true", "false", "auto"})
    EXPECT_NE(refusal_of(worldbody("<body><joint name=\"j\" limited=\"" + std::string(limited) + "\" range=\"2 1\"/></body>"))
                  .find("joint 'j' range \"2 1\" has lower 2 above upper 1"),
              std::string::npos) << limited;
  EXPECT_NE(refusal_of("<mujoco><default><default class=\"arm\"><joint range=\" 90  -90 \"/></default></default></mujoco>")
                .find("line 1: default class 'arm' joint range \" 90  -90 \" has lower 90 above upper -90"),
            std::string::npos);
  EXPECT_NE(refusal_of(worldbody("<body><joint type=\"slide\" range=\"0.1 0.1\"/></body>"))
                .find("range \"0.1 0.1\" is a single value; give lower below upper (\"0 0\" means no range)"),
            std::string::npos);
  EXPECT_NE(refusal_of("<mujoco><actuator><position joint=\"j\" ctrlrange=\"3 -3\"/></actuator></mujoco>")
                .find("position ctrlrange \"3 -3\" has lower 3 above upper -3"),
            std::string::npos);
  d.write("sub/j.xml", "<mujoco>\n<default>\n<joint range=\"1e-3 -1e-3\"/></default></mujoco>");
  EXPECT_EQ(refusal_of("<mujoco><include file=\"sub/j.xml\"/></mujoco>").rfind(
                m + ", included file 'sub/j.xml' line 3: default class 'main' joint range \"1e-3 -1e-3\" has lower 0.001 above", 0),
            0u);
  // "0 0" is MuJoCo's own "no range" (its default); a light's one-number range is no interval.
  EXPECT_EQ(refusal_of(worldbody("<body><joint range=\"0 0\" limited=\"false\"/><joint range=\"-1 1\"/></body>"
                                 "<light range=\"10\"/>")),
            "");
}

}  // namespace
}  // namespace armkin
