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
#include <vector>

#include "armkin/error.hpp"
#include "temp_dir.hpp"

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

// The InputError f throws ("" when none).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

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

}  // namespace
}  // namespace armkin
