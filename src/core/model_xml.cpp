// The model-file DOM (model_xml.hpp): one loader and one <include> splicer for every reader.
#include "model_xml.hpp"

#include <algorithm>
#include <string_view>
#include <system_error>
#include <vector>

#include "armkin/error.hpp"

namespace armkin::xml {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string error_text(const XMLDocument& doc) {
  return std::string(doc.ErrorName()) + (doc.ErrorLineNum() > 0 ? " at line " + std::to_string(doc.ErrorLineNum()) : "");
}

void load(XMLDocument& doc, const std::string& path, const std::string& what) {
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) throw InputError(what + " is not XML (" + error_text(doc) + ")");
}

namespace {

// stack holds the files being spliced (canonical), against cycles.
void splice(XMLElement* parent, const fs::path& model_dir, std::vector<std::string>& stack, const std::string& model,
            const IncludedFileCheck& check) {
  XMLDocument* doc = parent->GetDocument();
  for (XMLElement* c = parent->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();
    if (std::string_view(c->Name()) != "include") {
      splice(c, model_dir, stack, model, check);
      c = next;
      continue;
    }
    const char* attribute = c->Attribute("file");
    const std::string file = attribute ? attribute : "";
    if (file.empty()) throw InputError("model '" + model + "': an <include> without a file attribute");
    const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : model_dir / file;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw InputError("model '" + model + "' includes '" + file + "', which was not found (looked for " +
                       p.lexically_normal().string() + ")");
    const std::string key = fs::weakly_canonical(p).string();
    if (std::find(stack.begin(), stack.end(), key) != stack.end())
      throw InputError("model '" + model + "' includes '" + file + "' within itself");
    if (stack.size() > kMaxIncludeDepth)
      throw InputError("model '" + model + "': <include> nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
    XMLDocument sub;
    load(sub, p.string(), "included file '" + p.string() + "'");
    XMLElement* root = sub.RootElement();
    if (!root || std::string_view(root->Name()) != "mujoco")
      throw InputError("included file '" + p.string() + "' has no <mujoco> root element");
    if (check) check(root, file);
    stack.push_back(key);
    splice(root, model_dir, stack, model, check);
    stack.pop_back();
    tinyxml2::XMLNode* after = c;
    for (const tinyxml2::XMLNode* s = root->FirstChild(); s; s = s->NextSibling())
      after = parent->InsertAfterChild(after, s->DeepClone(doc));
    parent->DeleteChild(c);
    c = next;
  }
}

}  // namespace

void splice_includes(XMLElement* root, const fs::path& main_file, const std::string& model,
                     const IncludedFileCheck& check) {
  std::vector<std::string> stack{fs::weakly_canonical(main_file).string()};
  splice(root, fs::absolute(main_file).parent_path(), stack, model, check);
}

}  // namespace armkin::xml
