// Editing MJCF and URDF files as users have them (the model-I/O layer's document, src/core/model_xml.hpp),
// then compiling them.
#include "armkin/mujoco/model_file.hpp"
#include "load_xml.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>
#include <system_error>

#include "armkin/error.hpp"
#include "armkin/files.hpp"
#include "armkin/mujoco/version.hpp"
#include "core/model_xml.hpp"
#include "armkin/text.hpp"

namespace armkin::mj {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

const std::vector<Mujoco3Attribute>& mujoco3_physics_attributes() {
  // Each was checked against MuJoCo 2.2.2 (model_file_test rejects them one by one there): an
  // attribute MuJoCo 3 added that moves no frame. Never list one that places a body, joint or
  // site (pos, quat, axis, ref, range, alignfree, ...).
  static const std::vector<Mujoco3Attribute> table{
      {"position", "kv", ""},           {"position", "dampratio", ""},   {"position", "inheritrange", ""},
      {"position", "timeconst", ""},    {"intvelocity", "inheritrange", ""},
      {"general", "actdim", ""},        {"general", "actearly", ""},
      {"option", "integrator", "implicitfast"},
      {"option", "ls_iterations", ""},  {"option", "ls_tolerance", ""},  {"option", "ccd_iterations", ""},
      {"option", "ccd_tolerance", ""},  {"option", "sdf_iterations", ""}, {"option", "sdf_initpoints", ""},
      {"option", "actuatorgroupdisable", ""}, {"option", "o_friction", ""},
      {"flag", "eulerdamp", ""},        {"flag", "nativeccd", ""},       {"flag", "island", ""},
      {"flag", "autoreset", ""},
      {"joint", "actuatorfrcrange", ""}, {"joint", "actuatorfrclimited", ""}, {"joint", "actuatorgravcomp", ""},
      {"body", "gravcomp", ""},
      {"camera", "resolution", ""},     {"camera", "focal", ""},         {"camera", "focalpixel", ""},
      {"camera", "principal", ""},      {"camera", "principalpixel", ""}, {"camera", "sensorsize", ""},
      {"mesh", "maxhullvert", ""},
      {"compiler", "saveinertial", ""},
  };
  return table;
}

namespace {

// Kinematics never reads masses, but MuJoCo refuses a moving body without any ("mass and inertia
// of moving bodies must be larger than mjMINVAL"): URDF links without <inertial>, or MJCF bodies
// whose mass came from a mesh that was dropped. These lower bounds move no frame.
constexpr const char* kBoundMass = "1e-9";
constexpr const char* kBoundInertia = "1e-12";

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

bool exists_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// A directory attribute (meshdir, texturedir) relative to the model's directory.
fs::path asset_dir(const fs::path& model_dir, const std::string& dir) {
  if (dir.empty()) return model_dir;
  const fs::path d(dir);
  return d.is_absolute() ? d : model_dir / d;
}

// Every element under e, depth first, parents before children, except under <default> (defaults
// are not instances).
template <class F>
void for_each_element(XMLElement* e, const F& f) {
  for (XMLElement* c = e->FirstChildElement(); c;) {
    XMLElement* next = c->NextSiblingElement();  // f may delete c
    const bool is_default = std::string(c->Name()) == "default";
    if (f(c) && !is_default) for_each_element(c, f);
    c = next;
  }
}

struct MjcfDirs {
  std::string meshdir, texturedir, assetdir;
  bool strippath = false;
  bool has_boundmass = false, has_boundinertia = false;
};

MjcfDirs read_compiler(XMLElement* root) {
  MjcfDirs d;
  xml::for_each_element_all(root, [&](XMLElement* e) {
    if (std::string(e->Name()) != "compiler") return;
    if (e->Attribute("meshdir")) d.meshdir = attr(e, "meshdir");
    if (e->Attribute("texturedir")) d.texturedir = attr(e, "texturedir");
    if (e->Attribute("assetdir")) d.assetdir = attr(e, "assetdir");
    if (e->Attribute("strippath")) d.strippath = attr(e, "strippath") == "true";
    d.has_boundmass |= e->Attribute("boundmass") != nullptr;
    d.has_boundinertia |= e->Attribute("boundinertia") != nullptr;
  });
  return d;
}

// Where MuJoCo looks for an asset file: the path stripped when strippath is set, then an
// absolute path as it is, else under the asset directory.
fs::path mjcf_asset_path(const fs::path& model_dir, const std::string& dir, const std::string& file, bool strip) {
  fs::path f(file);
  if (strip) f = f.filename();
  if (f.is_absolute()) return f.lexically_normal();
  return (asset_dir(model_dir, dir) / f).lexically_normal();
}

XMLElement* last_compiler(XMLDocument& doc, XMLElement* root) {
  XMLElement* last = nullptr;
  for (XMLElement* c = root->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) last = c;
  if (!last) {
    last = doc.NewElement("compiler");
    root->InsertFirstChild(last);
  }
  return last;
}

std::string mesh_note(const ModelFileEdits& e, ModelFormat format) {
  const auto n = [](int k, const std::string& what) { return std::to_string(k) + " " + what + (k == 1 ? "" : "s"); };
  std::string s = "kinematics only: " + n(static_cast<int>(e.missing_files.size()), "mesh file") +
                  (e.missing_files.size() == 1 ? " is" : " are") + " missing (first: " + e.missing_files.front() +
                  "); dropped ";
  if (format == ModelFormat::kUrdf)
    s += "the " + n(e.mesh_geoms_dropped, "visual or collision mesh element") + " that use them";
  else
    s += "the " + n(e.mesh_assets_dropped, "mesh asset") + " and the " + n(e.mesh_geoms_dropped, "geom") + " that use them";
  if (e.contact_pairs_dropped > 0) s += ", and " + n(e.contact_pairs_dropped, "contact pair") + " naming those geoms";
  return s;
}

// kind: "mesh" or "height-field".
std::string missing_error(const std::string& path, const std::vector<std::string>& files, const std::string& kind) {
  return "model '" + path + "': " + std::to_string(files.size()) + " " + kind + " file" +
         (files.size() == 1 ? " is" : "s are") + " missing (first: " + files.front() +
         "); physics needs the collision geometry, so this command cannot run without them (kinematics-only "
         "commands drop the " + (kind == "mesh" ? "meshes" : "height fields") + ")";
}

// The other asset files dropped: textures and skins for any use (they only colour a picture),
// height fields for kinematics.
std::string asset_note(const ModelFileEdits& e, bool kinematics) {
  const auto n = [](int k, const std::string& what) { return std::to_string(k) + " " + what + (k == 1 ? "" : "s"); };
  const size_t files = e.missing_asset_files.size();
  std::vector<std::string> parts;
  if (e.textures_dropped > 0)
    parts.push_back(n(e.textures_dropped, "texture") +
                    (e.materials_edited > 0 ? " (unset on " + n(e.materials_edited, "material") + ")" : ""));
  if (e.skins_dropped > 0) parts.push_back(n(e.skins_dropped, "skin"));
  if (e.hfields_dropped > 0)
    parts.push_back(n(e.hfields_dropped, "height field") + " with the " + n(e.hfield_geoms_dropped, "geom") +
                    (e.hfield_geoms_dropped == 1 ? " that uses it" : " that use them"));
  std::string list;
  for (size_t i = 0; i < parts.size(); ++i)
    list += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  return std::string(kinematics ? "kinematics only: " : "") + std::to_string(files) + " asset file" +
         (files == 1 ? " is" : "s are") + " missing (first: " + e.missing_asset_files.front() + "); dropped " + list +
         (kinematics ? "" : " (textures and skins only colour a picture)");
}

// ---------------------------------------------------------------------------------------- MJCF

// doc: read_model_file's, includes spliced and numbers checked.
void prepare_mjcf(XMLDocument& doc, const fs::path& model_dir, PreparedModel& out, const ModelFileOptions& options,
                  int version) {
  XMLElement* root = doc.RootElement();
  const MjcfDirs dirs = read_compiler(root);
  const std::string meshdir = dirs.meshdir.empty() ? dirs.assetdir : dirs.meshdir;
  const std::string texturedir = dirs.texturedir.empty() ? dirs.assetdir : dirs.texturedir;
  ModelFileEdits& edits = out.edits;
  const bool kinematics = options.use == ModelUse::kKinematics;

  // Mesh assets whose files are missing; for kinematics, they and their geoms go.
  std::set<std::string> dropped_meshes;
  for_each_element(root, [&](XMLElement* e) {
    if (std::string(e->Name()) != "mesh" || !e->Attribute("file")) return true;
    const std::string file = attr(e, "file");
    const fs::path p = mjcf_asset_path(model_dir, meshdir, file, dirs.strippath);
    if (exists_file(p)) return true;
    edits.missing_files.push_back(p.string());
    if (kinematics) {
      dropped_meshes.insert(e->Attribute("name") ? attr(e, "name") : fs::path(file).stem().string());
      ++edits.mesh_assets_dropped;
      e->Parent()->DeleteChild(e);
      return false;
    }
    return true;
  });
  if (!kinematics && !edits.missing_files.empty())
    throw InputError(missing_error(out.path, edits.missing_files, "mesh"));

  // The other assets with files: textures (with a cube's six faces), skins and height fields.
  // Textures and skins only colour a picture, so they go for any use; height fields are
  // collision geometry, dropped with their geoms for kinematics only, as meshes are.
  std::set<std::string> dropped_textures, dropped_hfields;
  std::vector<std::string> missing_hfields;
  for_each_element(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    const bool texture = tag == "texture";
    if (!texture && tag != "skin" && tag != "hfield") return true;
    std::vector<std::string> missing;
    for (const char* a : {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"}) {
      if (!e->Attribute(a) || (!texture && std::string_view(a) != "file")) continue;
      const fs::path p = mjcf_asset_path(model_dir, texture ? texturedir : meshdir, attr(e, a), dirs.strippath);
      if (!exists_file(p)) missing.push_back(p.string());
    }
    if (missing.empty()) return true;
    if (tag == "hfield" && !kinematics) {
      missing_hfields.insert(missing_hfields.end(), missing.begin(), missing.end());
      return true;
    }
    edits.missing_asset_files.insert(edits.missing_asset_files.end(), missing.begin(), missing.end());
    // MuJoCo names an unnamed asset after its file, without directories and extension.
    const std::string name = e->Attribute("name") ? attr(e, "name") : fs::path(attr(e, "file")).stem().string();
    if (texture) {
      if (!name.empty()) dropped_textures.insert(name);  // a cube of faces only has no name to refer to
      ++edits.textures_dropped;
    } else if (tag == "hfield") {
      if (!name.empty()) dropped_hfields.insert(name);
      ++edits.hfields_dropped;
    } else {
      ++edits.skins_dropped;
    }
    e->Parent()->DeleteChild(e);
    return false;
  });
  if (!missing_hfields.empty()) throw InputError(missing_error(out.path, missing_hfields, "height-field"));
  // A material that names a dropped texture (MuJoCo 3: or a <layer> of it) keeps its colour.
  if (!dropped_textures.empty())
    xml::for_each_element_all(root, [&](XMLElement* m) {
      if (std::string_view(m->Name()) != "material") return;
      bool edited = m->Attribute("texture") && dropped_textures.count(attr(m, "texture")) > 0;
      if (edited) m->DeleteAttribute("texture");
      for (XMLElement* l = m->FirstChildElement("layer"); l;) {
        XMLElement* next = l->NextSiblingElement("layer");
        if (l->Attribute("texture") && dropped_textures.count(attr(l, "texture"))) {
          m->DeleteChild(l);
          edited = true;
        }
        l = next;
      }
      edits.materials_edited += edited;
    });

  std::set<std::string> dropped_geoms;
  if (!dropped_meshes.empty() || !dropped_hfields.empty()) {
    for_each_element(root, [&](XMLElement* e) {
      if (std::string(e->Name()) != "geom") return true;
      const bool mesh = dropped_meshes.count(attr(e, "mesh")) > 0;
      const bool hfield = e->Attribute("hfield") && dropped_hfields.count(attr(e, "hfield")) > 0;
      if (!mesh && !hfield) return true;
      if (e->Attribute("name")) dropped_geoms.insert(attr(e, "name"));
      ++(mesh ? edits.mesh_geoms_dropped : edits.hfield_geoms_dropped);
      e->Parent()->DeleteChild(e);
      return false;
    });
    for_each_element(root, [&](XMLElement* e) {
      if (std::string(e->Name()) != "pair") return true;
      if (!dropped_geoms.count(attr(e, "geom1")) && !dropped_geoms.count(attr(e, "geom2"))) return true;
      ++edits.contact_pairs_dropped;
      e->Parent()->DeleteChild(e);
      return false;
    });
  }
  if (!dropped_meshes.empty()) edits.notes.push_back(mesh_note(edits, ModelFormat::kMjcf));
  if (!edits.missing_asset_files.empty()) edits.notes.push_back(asset_note(edits, kinematics));

  // MuJoCo 3 attributes that this MuJoCo rejects and kinematics does not read.
  if (kinematics && rejects_mujoco3_attributes(version)) {
    std::vector<std::pair<std::string, int>> counts;  // "kv on position", in first-seen order
    xml::for_each_element_all(root, [&](XMLElement* e) {
      for (const auto& a : mujoco3_physics_attributes()) {
        if (a.element != e->Name() || !e->Attribute(a.attribute.c_str())) continue;
        if (!a.value.empty() && attr(e, a.attribute.c_str()) != a.value) continue;
        e->DeleteAttribute(a.attribute.c_str());
        const std::string label = a.value.empty() ? a.attribute + " on " + a.element
                                                  : a.attribute + "=\"" + a.value + "\" on " + a.element;
        auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == label; });
        if (it == counts.end())
          counts.emplace_back(label, 1);
        else
          ++it->second;
      }
    });
    if (!counts.empty()) {
      std::string list;
      for (const auto& [label, n] : counts) {
        edits.attributes_dropped.push_back(label + " (" + std::to_string(n) + ")");
        list += (list.empty() ? "" : ", ") + edits.attributes_dropped.back();
      }
      edits.notes.push_back("kinematics only: dropped MuJoCo 3 attributes that MuJoCo " + version_text(version) +
                            " rejects and kinematics does not read: " + list);
    }
  }

  if (edits.notes.empty()) return;  // compiles from its own path, as it is

  // The edited text is compiled from elsewhere: make every file it names absolute.
  xml::for_each_element_all(root, [&](XMLElement* e) {
    const std::string name = e->Name();
    if (name == "mesh" || name == "hfield" || name == "skin") {
      if (e->Attribute("file"))
        e->SetAttribute("file", mjcf_asset_path(model_dir, meshdir, attr(e, "file"), dirs.strippath).c_str());
    } else if (name == "texture") {
      for (const char* a : {"file", "fileright", "fileleft", "fileup", "filedown", "filefront", "fileback"})
        if (e->Attribute(a)) e->SetAttribute(a, mjcf_asset_path(model_dir, texturedir, attr(e, a), dirs.strippath).c_str());
    } else if (name == "compiler") {
      for (const char* a : {"meshdir", "texturedir", "assetdir", "strippath"}) e->DeleteAttribute(a);
    }
  });
  if (!dropped_meshes.empty() || !dropped_hfields.empty()) {
    XMLElement* c = last_compiler(doc, root);
    if (!dirs.has_boundmass) c->SetAttribute("boundmass", kBoundMass);
    if (!dirs.has_boundinertia) c->SetAttribute("boundinertia", kBoundInertia);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
}

// ---------------------------------------------------------------------------------------- URDF

// Where a URDF mesh file may be, in order: as written relative to the URDF's directory (or the
// path of a file:// URI), a package:// path under the URDF's directory or its parent (armkin
// knows no ROS packages), then where MuJoCo looks (the name without its directories, under
// meshdir, when strippath is on, as it is by default for URDF).
std::vector<fs::path> urdf_mesh_candidates(const fs::path& dir, const std::string& meshdir, bool strip,
                                           const std::string& filename) {
  std::vector<fs::path> out;
  const std::string pkg = "package://", file = "file://";
  std::string plain = filename;
  if (filename.rfind(pkg, 0) == 0) {
    const std::string rest = filename.substr(pkg.size());
    const size_t slash = rest.find('/');
    const std::string inside = slash == std::string::npos ? rest : rest.substr(slash + 1);
    out.push_back((dir / inside).lexically_normal());
    out.push_back((dir / ".." / inside).lexically_normal());
    plain = inside;
  } else if (filename.rfind(file, 0) == 0) {
    plain = filename.substr(file.size());
    out.push_back(fs::path(plain).lexically_normal());
  } else {
    const fs::path p(filename);
    out.push_back(p.is_absolute() ? p.lexically_normal() : (dir / p).lexically_normal());
  }
  fs::path f(plain);
  if (strip) f = f.filename();
  out.push_back(f.is_absolute() ? f.lexically_normal() : (asset_dir(dir, meshdir) / f).lexically_normal());
  return out;
}

// URDF's joint types, as MuJoCo 2.2.2 takes them after armkin's edits. An unknown type ("Revolute",
// "ball", "", ...) crashes MuJoCo 2.2.2's URDF parser (SIGSEGV, no message), so every <joint> of the
// <robot> is checked first. "floating" is URDF, but MuJoCo makes it a free joint, which it allows
// only on a top-level body, and with fixed links kept as bodies no link is top-level.
void check_urdf_joint_types(const XMLElement* robot, const std::string& path) {
  static const std::vector<std::string> types{"revolute", "continuous", "prismatic", "fixed", "planar"};
  const std::string use = "; use revolute, continuous, prismatic, fixed or planar";
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string where = "model '" + path + "' line " + std::to_string(j->GetLineNum()) + ": joint '" + attr(j, "name") + "'";
    if (!j->Attribute("type")) throw InputError(where + " has no type" + use);
    const std::string type = attr(j, "type");
    if (std::find(types.begin(), types.end(), type) != types.end()) continue;
    if (type == "floating")
      throw InputError(where + " is floating: MuJoCo " + version_text(mj_version()) +
                       " makes it a free joint, allowed only on a top-level body, and armkin keeps every link a body" + use);
    std::string lower = type;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool case_only = lower == "floating" || std::find(types.begin(), types.end(), lower) != types.end();
    throw InputError(where + " has type \"" + type + "\", which is not a URDF joint type" + use +
                     (case_only ? " (types are lower case)" : ""));
  }
}

// What MuJoCo's URDF path took silently and urdfdom refuses (or ignores), refused here for both
// readers alike: a revolute or prismatic joint without <limit> (urdfdom: "no limit"; MuJoCo made
// it unlimited), a <limit> with lower above upper or equal to it (MuJoCo made the joint
// unlimited) or without lower or upper (read as 0 by the URDF rule), and <mimic> (both readers ignored it, so the
// mimicking joint moved freely).
void check_urdf_joints(const XMLElement* robot, const std::string& path) {
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string type = attr(j, "type");
    const std::string where = "model '" + path + "' line " + std::to_string(j->GetLineNum()) + ": joint '" + attr(j, "name") + "'";
    if (const XMLElement* m = j->FirstChildElement("mimic"))
      throw InputError("model '" + path + "' line " + std::to_string(m->GetLineNum()) + ": joint '" + attr(j, "name") +
                       "' has <mimic>, which armkin does not model (its chain coordinates are independent); "
                       "remove the <mimic> or make the joint fixed");
    if (type != "revolute" && type != "prismatic") continue;
    const XMLElement* limit = j->FirstChildElement("limit");
    if (!limit)
      throw InputError(where + " is " + type + " and has no <limit>; give <limit lower=\"...\" upper=\"...\"> "
                       "(or make it continuous)");
    // URDF reads an absent bound as 0, which a <limit effort velocity> rarely means.
    for (const char* side : {"lower", "upper"})
      if (!limit->Attribute(side))
        throw InputError(where + " is " + type + " and its <limit> has no " + side +
                         "; give both lower and upper (URDF would read the missing one as 0)");
    double lower = 0, upper = 0;
    if (!xml::parse_number(attr(limit, "lower"), lower))
      throw InputError(where + ": <limit lower> \"" + attr(limit, "lower") + "\" is not a number");
    if (!xml::parse_number(attr(limit, "upper"), upper))
      throw InputError(where + ": <limit upper> \"" + attr(limit, "upper") + "\" is not a number");
    if (lower > upper)
      throw InputError(where + ": <limit> has lower " + number_text(lower) + " above upper " + number_text(upper) +
                       "; an empty range has no pose");
    // MuJoCo ignores such a limit (with a warning) and the joint moves freely; urdfdom holds it.
    if (lower == upper)
      throw InputError(where + ": <limit> has lower and upper both " + number_text(lower) +
                       ", which MuJoCo ignores, leaving the joint unlimited; make the joint fixed, or give a range");
  }
}

void prepare_urdf(XMLDocument& doc, const fs::path& dir, PreparedModel& out, const ModelFileOptions& options) {
  XMLElement* robot = doc.RootElement();
  check_urdf_joint_types(robot, out.path);
  check_urdf_joints(robot, out.path);
  ModelFileEdits& edits = out.edits;
  const bool kinematics = options.use == ModelUse::kKinematics;

  // MuJoCo's URDF extension: <mujoco><compiler .../></mujoco> inside <robot>.
  XMLElement* mujoco = robot->FirstChildElement("mujoco");
  if (!mujoco) {
    mujoco = doc.NewElement("mujoco");
    robot->InsertFirstChild(mujoco);
  }
  XMLElement* compiler = mujoco->FirstChildElement("compiler");
  if (!compiler) compiler = mujoco->InsertNewChildElement("compiler");
  const std::string meshdir = attr(compiler, "meshdir");
  const bool strip = compiler->Attribute("strippath") ? attr(compiler, "strippath") == "true" : true;

  std::set<std::string> missing;
  for (XMLElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    for (XMLElement* g = link->FirstChildElement(); g;) {
      XMLElement* next = g->NextSiblingElement();
      const std::string kind = g->Name();
      XMLElement* mesh = nullptr;
      if (kind == "visual" || kind == "collision")
        if (XMLElement* geometry = g->FirstChildElement("geometry")) mesh = geometry->FirstChildElement("mesh");
      if (mesh && mesh->Attribute("filename")) {
        const auto candidates = urdf_mesh_candidates(dir, meshdir, strip, attr(mesh, "filename"));
        const auto found = std::find_if(candidates.begin(), candidates.end(), exists_file);
        if (found != candidates.end()) {
          mesh->SetAttribute("filename", found->string().c_str());
        } else {
          if (missing.insert(candidates.front().string()).second) edits.missing_files.push_back(candidates.front().string());
          if (kinematics) {
            ++edits.mesh_geoms_dropped;
            link->DeleteChild(g);
          }
        }
      }
      g = next;
    }
  }
  if (!edits.missing_files.empty()) {
    if (!kinematics) throw InputError(missing_error(out.path, edits.missing_files, "mesh"));
    edits.mesh_assets_dropped = static_cast<int>(edits.missing_files.size());
    edits.notes.push_back(mesh_note(edits, ModelFormat::kUrdf));
  }

  // Fixed links stay bodies (MuJoCo's URDF default fuses them away, and a tool frame with them);
  // mesh paths are absolute now, so MuJoCo must not strip them.
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("strippath", "false");
  edits.fixed_links_kept = true;
  if (kinematics) {
    if (!compiler->Attribute("boundmass")) compiler->SetAttribute("boundmass", kBoundMass);
    if (!compiler->Attribute("boundinertia")) compiler->SetAttribute("boundinertia", kBoundInertia);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  out.source_lines.push_back(robot->GetLineNum());
  xml::for_each_element_all(robot, [&](XMLElement* e) { out.source_lines.push_back(e->GetLineNum()); });
}

// A fresh directory of armkin's own for one edited model, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "armkin-model-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace


PreparedModel prepare_model_file(ModelFile& file, const ModelFileOptions& options) {
  ModelFile::Dom& dom = file.dom();
  if (dom.prepared) throw std::logic_error("prepare_model_file: '" + file.path() + "' was prepared already");
  dom.prepared = true;
  PreparedModel out;
  out.path = file.path();
  out.format = file.format();
  if (file.format() == ModelFormat::kMjcf)
    prepare_mjcf(dom.doc, file.dir(), out, options, options.mujoco_version > 0 ? options.mujoco_version : mj_version());
  else
    prepare_urdf(dom.doc, file.dir(), out, options);
  return out;
}

PreparedModel prepare_model_file(const std::string& path, const ModelFileOptions& options) {
  ModelFile file = read_model_file(path);
  return prepare_model_file(file, options);
}

namespace {

// MuJoCo's "line N" of a URDF error is a line of the edited text: rewritten in place to the user's
// line of the same element. False when there is no such number or element.
bool user_lines(const PreparedModel& prepared, char* error, size_t size) {
  if (prepared.source_lines.empty()) return false;
  const std::string text = error;
  const size_t at = text.find("line ");
  if (at == std::string::npos) return false;
  size_t end = at + 5;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
  if (end == at + 5) return false;
  const int line = std::atoi(text.c_str() + at + 5);
  XMLDocument edited;
  if (edited.Parse(prepared.xml.c_str()) != tinyxml2::XML_SUCCESS || !edited.RootElement()) return false;
  std::vector<int> lines{edited.RootElement()->GetLineNum()};
  xml::for_each_element_all(edited.RootElement(), [&](XMLElement* e) { lines.push_back(e->GetLineNum()); });
  if (lines.size() != prepared.source_lines.size()) return false;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] != line) continue;
    if (prepared.source_lines[i] <= 0) return false;
    const std::string fixed = text.substr(0, at) + "line " + std::to_string(prepared.source_lines[i]) + text.substr(end);
    std::snprintf(error, size, "%s", fixed.c_str());
    return true;
  }
  return false;
}

}  // namespace

ModelPtr compile_prepared(const PreparedModel& prepared) {
  check_linked_version();  // a library user's start-up: one MuJoCo's headers, another's library
  char error[1000] = "";
  auto reject = [&](const std::string& where) {
    throw InputError("MuJoCo rejected model '" + prepared.path + "'" + where + ": " + one_line(error));
  };
  if (prepared.xml.empty()) {
    mjModel* m = load_xml(prepared.path.c_str(), error, sizeof(error));
    if (!m) reject("");
    return ModelPtr(m);
  }
  TempDir tmp;
  const fs::path file = tmp.path() / (prepared.format == ModelFormat::kUrdf ? "model.urdf" : "model.xml");
  write_output_file(file, prepared.xml, "the edited model");
  mjModel* m = load_xml(file.c_str(), error, sizeof(error));
  if (!m) {
    if (user_lines(prepared, error, sizeof(error))) reject("");
    reject(" (after armkin's edits for " + format_name(prepared.format) + ")");
  }
  return ModelPtr(m);
}

LoadedModel load_model_file(const std::string& path, const ModelFileOptions& options) {
  ModelFile file = read_model_file(path);
  return load_model_file(file, options);
}

LoadedModel load_model_file(ModelFile& file, const ModelFileOptions& options) {
  PreparedModel prepared = prepare_model_file(file, options);
  LoadedModel out;
  out.model = compile_prepared(prepared);
  out.path = prepared.path;
  out.format = prepared.format;
  out.edits = std::move(prepared.edits);
  out.notes = out.edits.notes;
  return out;
}

Arm load_arm(const std::string& model_path, const ChainSpec& spec, const ModelFileOptions& options) {
  Arm arm;
  arm.model_path = model_path.empty() ? default_model_path() : model_path;
  LoadedModel loaded = load_model_file(arm.model_path, options);
  arm.notes = std::move(loaded.notes);
  arm.model = std::move(loaded.model);
  arm.arrays = kinematic_arrays(arm.model.get());
  arm.chain = extract_chain(arm.arrays, spec);
  return arm;
}

}  // namespace armkin::mj
