// The one <include> splicer (src/core/model_xml): in place and in order, relative to the main
// file's directory, each included file checked before it is spliced, and one-line refusals for
// a missing file, a cycle and a file without a <mujoco> root.
#include "core/model_xml.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "armkin/error.hpp"

namespace armkin {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path = fs::temp_directory_path() / ("armkin-model-xml-" + std::to_string(::getpid()));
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

std::string refusal(const Dir& d, const std::string& main) {
  tinyxml2::XMLDocument doc;
  xml::load(doc, (d.path / main).string(), "model");
  try {
    xml::splice_includes(doc.RootElement(), d.path / main, main);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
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

}  // namespace
}  // namespace armkin
