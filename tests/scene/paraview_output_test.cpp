// The ParaView files of a snapshot read back with an XML parser (libxml2) and checked against
// the State they were written from: the contact network, the grains' vectors, the bucket's
// parts and pose, and the .pvd collection.
#include <gtest/gtest.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <charconv>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "dem/particles.h"
#include "dem/random.h"
#include "dem/state_hash.h"
#include "dem/step.h"
#include "scene/contact_network.h"
#include "scene/input_error.h"
#include "scene/prototype_library.h"
#include "scene/pvd_collection.h"
#include "scene/vtk_contacts.h"
#include "scene/vtk_particles.h"
#include "scene/vtk_tool.h"
#include "heap_fixture.h"
#include "temp_dir.h"

namespace scene {
namespace {

// a heap of grains fallen onto a floor slab: grain-grain and grain-floor contacts
using test_fixtures::Heap;

Heap settled_heap() {
  Heap s = test_fixtures::falling_heap();
  for (int i = 0; i < 3000; ++i) dem::step(s.model, s.state);  // 0.36 s: fallen and heaped
  return s;
}

struct XmlDoc {
  explicit XmlDoc(const std::filesystem::path& file) : doc(xmlReadFile(file.c_str(), nullptr, XML_PARSE_NONET)) {}
  ~XmlDoc() { xmlFreeDoc(doc); }
  XmlDoc(const XmlDoc&) = delete;
  XmlDoc& operator=(const XmlDoc&) = delete;
  xmlDoc* doc;
};

std::string attribute(const xmlNode* node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  const std::string out = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return out;
}

bool named(const xmlNode* node, const char* name) {
  return node->type == XML_ELEMENT_NODE && xmlStrcmp(node->name, reinterpret_cast<const xmlChar*>(name)) == 0;
}

// every element called `name` below node, in document order
void collect(const xmlNode* node, const char* name, std::vector<const xmlNode*>& out) {
  for (const xmlNode* c = node->children; c; c = c->next) {
    if (named(c, name)) out.push_back(c);
    collect(c, name, out);
  }
}

std::vector<const xmlNode*> elements(const XmlDoc& xml, const char* name) {
  std::vector<const xmlNode*> out;
  collect(xmlDocGetRootElement(xml.doc), name, out);
  return out;
}

std::vector<double> numbers(const xmlNode* node) {
  xmlChar* text = xmlNodeGetContent(node);
  std::istringstream in(reinterpret_cast<const char*>(text));
  xmlFree(text);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

// the DataArray called name (Points': unnamed) inside the element `section` (CellData, PointData,
// FieldData, Points, Lines)
std::vector<double> data_array(const XmlDoc& xml, const char* section, const std::string& name) {
  for (const xmlNode* s : elements(xml, section))
    for (const xmlNode* c = s->children; c; c = c->next)
      if (named(c, "DataArray") && attribute(c, "Name") == name) return numbers(c);
  ADD_FAILURE() << "no " << section << " DataArray " << name;
  return {};
}

std::size_t piece_count(const XmlDoc& xml, const char* what) {
  const std::vector<const xmlNode*> pieces = elements(xml, "Piece");
  EXPECT_EQ(pieces.size(), 1u);
  return pieces.empty() ? 0 : std::stoul(attribute(pieces.front(), what));
}

// 9 significant digits in the files
void expect_close(double written, double value) { EXPECT_NEAR(written, value, 1e-8 * std::max(1.0, std::abs(value))); }

TEST(ParaViewOutput, TheContactNetworkIsTheNextStepsContacts) {
  Heap heap = settled_heap();
  const std::uint64_t before = dem::state_hash(heap.state);
  const ContactNetwork network = contact_network(heap.model, heap.state);
  EXPECT_EQ(dem::state_hash(heap.state), before) << "the network changed the State";

  // the step from this State detects the same contacts at the same positions
  dem::State next = heap.state;
  dem::step(heap.model, next);
  const dem::Workspace& w = next.work;
  std::size_t k = 0, grain_pairs = 0, tool_pairs = 0;
  for (std::size_t p = 0; p < next.neighbours.particle_pairs.size(); ++p) {
    if (!w.particle_contact[p].touching) continue;
    ++grain_pairs;
    ASSERT_LT(k, network.links.size());
    const ContactLink& link = network.links[k++];
    EXPECT_EQ(link.particle_a, next.neighbours.particle_pairs[p].a);
    EXPECT_EQ(link.particle_b, next.neighbours.particle_pairs[p].b);
    EXPECT_EQ(link.force_on_b_N, w.particle_force[p].force_on_b_N);
    EXPECT_EQ(link.normal_force_N, w.particle_force[p].force_on_b_N.dot(w.particle_contact[p].normal));
    EXPECT_GE(link.normal_force_N, 0.0);  // the contact law never pulls
  }
  for (std::size_t p = 0; p < next.neighbours.part_pairs.size(); ++p) {
    if (!w.part_contact[p].touching) continue;
    ++tool_pairs;
    ASSERT_LT(k, network.links.size());
    const ContactLink& link = network.links[k++];
    EXPECT_EQ(link.particle_a, next.neighbours.part_pairs[p].particle);
    EXPECT_EQ(link.particle_b, -1);
    EXPECT_EQ(link.force_on_b_N, w.part_force[p].force_on_b_N);
  }
  EXPECT_EQ(k, network.links.size());
  EXPECT_GE(grain_pairs, 5u) << "the heap has grain contacts";
  EXPECT_GE(tool_pairs, 5u) << "and floor contacts";
  EXPECT_EQ(network.angular_velocity_rad_s, w.angular_velocity_rad_s);

  // each grain's sum balances what its contacts put on it
  std::vector<dem::Vec3> sum(heap.state.particles.size(), dem::Vec3::Zero());
  for (const ContactLink& link : network.links) {
    sum[std::size_t(link.particle_a)] -= link.force_on_b_N;
    if (link.particle_b >= 0) sum[std::size_t(link.particle_b)] += link.force_on_b_N;
  }
  EXPECT_EQ(sum, network.contact_force_N);
}

TEST(ParaViewOutput, TheFilesReadBackWithTheStatesValues) {
  const scene_test::TempDir dir;
  Heap heap = settled_heap();
  const dem::State& s = heap.state;
  const dem::Particles& p = s.particles;
  const ContactNetwork network = contact_network(heap.model, s);
  std::vector<dem::ConvexPolyhedron> prototypes;
  for (const dem::ParticleShape& shape : heap.model.shapes) prototypes.push_back(shape.shape);
  write_particles_vtp(dir.path() / "dig-0000.vtp", {0.25, p.position_m, p.orientation, p.size_m, p.shape,
                                                    p.velocity_m_s, prototypes, network.angular_velocity_rad_s,
                                                    network.contact_force_N});
  write_contacts_vtp(dir.path() / "contacts-0000.vtp", 0.25, network, p.position_m);
  write_tool_vtp(dir.path() / "bucket-0000.vtp", 0.25, heap.model.bodies[0], s.bodies[0]);

  // the contact network: one polyline per contact, through the contact point
  const XmlDoc contacts(dir.path() / "contacts-0000.vtp");
  ASSERT_NE(contacts.doc, nullptr);
  const std::size_t links = network.links.size();
  EXPECT_EQ(piece_count(contacts, "NumberOfLines"), links);
  const std::vector<double> normal = data_array(contacts, "CellData", "normal_force_N");
  const std::vector<double> b = data_array(contacts, "CellData", "particle_b");
  const std::vector<double> offsets = data_array(contacts, "Lines", "offsets");
  const std::vector<double> points = data_array(contacts, "Points", "");
  ASSERT_EQ(normal.size(), links);
  ASSERT_EQ(offsets.size(), links);
  std::size_t first = 0;
  for (std::size_t k = 0; k < links; ++k) {
    const ContactLink& link = network.links[k];
    expect_close(normal[k], link.normal_force_N);
    EXPECT_EQ(b[k], link.particle_b);
    const std::size_t corners = std::size_t(offsets[k]) - first;
    EXPECT_EQ(corners, link.particle_b >= 0 ? 3u : 2u);
    for (int c = 0; c < 3; ++c) {
      expect_close(points[3 * first + std::size_t(c)], p.position_m[std::size_t(link.particle_a)][c]);
      expect_close(points[3 * (first + 1) + std::size_t(c)], link.point_m[c]);
    }
    first += corners;
  }
  EXPECT_EQ(points.size(), 3 * first);
  EXPECT_EQ(data_array(contacts, "PointData", "normal_force_N").size(), first);
  EXPECT_EQ(data_array(contacts, "FieldData", "TIME"), std::vector<double>{0.25});

  // the grains: velocity, angular velocity and contact force on every face
  const XmlDoc grains(dir.path() / "dig-0000.vtp");
  ASSERT_NE(grains.doc, nullptr);
  const std::vector<double> velocity = data_array(grains, "CellData", "velocity_m_s");
  const std::vector<double> spin = data_array(grains, "CellData", "angular_velocity_rad_s");
  const std::vector<double> force = data_array(grains, "CellData", "contact_force_N");
  std::size_t cell = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t faces = prototypes[std::size_t(p.shape[i])].faces().size();
    for (std::size_t f = 0; f < faces; ++f, ++cell)
      for (int c = 0; c < 3; ++c) {
        expect_close(velocity[3 * cell + std::size_t(c)], p.velocity_m_s[i][c]);
        expect_close(spin[3 * cell + std::size_t(c)], network.angular_velocity_rad_s[i][c]);
        expect_close(force[3 * cell + std::size_t(c)], network.contact_force_N[i][c]);
      }
  }
  EXPECT_EQ(cell, piece_count(grains, "NumberOfPolys"));
  EXPECT_EQ(velocity.size(), 3 * cell);

  // the tool: its parts' faces at its pose
  const XmlDoc tool(dir.path() / "bucket-0000.vtp");
  ASSERT_NE(tool.doc, nullptr);
  EXPECT_EQ(piece_count(tool, "NumberOfPolys"), heap.model.bodies[0].parts[0].shape.faces().size());
  EXPECT_EQ(piece_count(tool, "NumberOfPoints"), heap.model.bodies[0].parts[0].shape.vertices().size());
  const std::vector<double> position = data_array(tool, "FieldData", "position_m");
  ASSERT_EQ(position.size(), 3u);
  for (int c = 0; c < 3; ++c) expect_close(position[std::size_t(c)], s.bodies[0].pose.position_m[c]);
  EXPECT_EQ(data_array(tool, "FieldData", "orientation_wxyz").size(), 4u);
}

TEST(ParaViewOutput, TheCollectionListsTheSnapshotsWithTheirTimes) {
  const scene_test::TempDir dir;
  const std::vector<CollectionEntry> entries = {{0.0, "dig-0000.vtp"}, {0.1000122, "dig-0001.vtp"}};
  write_pvd(dir.path() / "dig.pvd", entries);
  const XmlDoc pvd(dir.path() / "dig.pvd");
  ASSERT_NE(pvd.doc, nullptr);
  EXPECT_EQ(attribute(xmlDocGetRootElement(pvd.doc), "type"), "Collection");
  const std::vector<const xmlNode*> sets = elements(pvd, "DataSet");
  ASSERT_EQ(sets.size(), entries.size());
  for (std::size_t k = 0; k < sets.size(); ++k) {
    EXPECT_EQ(std::stod(attribute(sets[k], "timestep")), entries[k].time_s);
    EXPECT_EQ(attribute(sets[k], "file"), entries[k].file);
  }
  // a resumed run takes the times back from the snapshots
  write_contacts_vtp(dir.path() / "c.vtp", 0.1000122, ContactNetwork{}, {});
  EXPECT_EQ(read_vtp_time(dir.path() / "c.vtp"), 0.1000122);
  EXPECT_THROW(read_vtp_time(dir.path() / "dig.pvd"), InputError);
}

}  // namespace
}  // namespace scene
