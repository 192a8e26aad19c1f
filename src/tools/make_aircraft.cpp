// make_aircraft: builds the demo's low-poly aircraft and writes it as a glTF 2.0 binary (.glb).
//
//   make_aircraft OUT.glb
//
// Axis convention (glTF, and README's Conventions): right-handed, +Y up, the front faces +Z and the
// right side is -X. So the nose points to +Z, the canopy to +Y, the RIGHT wing (green navigation
// light) to -X and the LEFT wing (red navigation light) to +X. The fuselage is about 1.0 long along
// Z, the span 1.1 along X.
//
// Colours are chosen to be read at a glance from any angle: light grey on every upper surface, dark
// blue-grey on every lower surface (fuselage belly, undersides of wings and tailplane), a dark
// canopy, a yellow propeller, and red/green wing tips.
//
// The output is byte-for-byte deterministic, so a test can compare it with the committed asset:
//  - every position is rounded to a 1/8192 grid before it is stored, and normals are computed
//    from the rounded positions with +, -, *, / and sqrt only (correctly rounded in IEEE), so a
//    last-bit difference in another libm's sin/cos changes nothing unless a value sits right on
//    a rounding boundary of the grid;
//  - the JSON is written with nlohmann::ordered_json (insertion order, locale-independent
//    number output);
//  - vertex sharing uses std::map, never an unordered container.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace {

using glm::dvec2;
using glm::dvec3;

constexpr double kPi = 3.14159265358979323846;

// -------------------------------------------------------------------------------------------------
// Materials: one primitive per material, in this order.

enum Material : int {
  kUpper,
  kLower,
  kCanopy,
  kPropeller,
  kNavRed,
  kNavGreen,
  kStripe,
  kMaterialCount
};

struct MaterialDef {
  const char* name;
  double r, g, b;
};

constexpr std::array<MaterialDef, kMaterialCount> kMaterials = {{
    // Belly and canopy are light enough to stand out 3:1 from the dark background and the grid
    // on a projector (tests/golden/contrast), and differ from the top in hue and brightness.
    {"upper_light_grey", 0.86, 0.87, 0.89},
    {"lower_lavender", 0.80, 0.76, 1.00},
    {"canopy_steel_blue", 0.62, 0.68, 0.80},
    {"propeller_yellow", 0.95, 0.72, 0.04},
    {"nav_light_red_left_wing", 0.85, 0.04, 0.03},
    {"nav_light_green_right_wing", 0.03, 0.65, 0.12},
    // The right wing's band: which wing is which without telling red from green.
    {"band_right_wing", 0.05, 0.06, 0.10},
}};
constexpr double kRoughness = 0.6;

// -------------------------------------------------------------------------------------------------
// Flat-shaded triangle soup, one per material.

// Positions are stored as multiples of 1/kGrid (see the header comment).
constexpr double kGrid = 8192.0;

dvec3 snap_to_grid(const dvec3& p) { return glm::round(p * kGrid) / kGrid; }

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
};

class Primitive {
 public:
  // Adds triangle (a, b, c) with its face normal, wound counter-clockwise as seen from the side
  // that `outward` points to (glTF front faces are counter-clockwise).
  void add_triangle(dvec3 a, dvec3 b, dvec3 c, const dvec3& outward) {
    a = snap_to_grid(a);
    b = snap_to_grid(b);
    c = snap_to_grid(c);
    dvec3 n = glm::cross(b - a, c - a);
    const double len = std::sqrt(glm::dot(n, n));
    if (!(len > 1e-10)) throw std::runtime_error("degenerate triangle");
    n /= len;
    if (glm::dot(n, outward) < 0.0) {
      std::swap(b, c);
      n = -n;
    }
    for (const dvec3& p : {a, b, c}) indices_.push_back(vertex_index({glm::vec3(p), glm::vec3(n)}));
  }

  const std::vector<Vertex>& vertices() const { return vertices_; }
  const std::vector<uint16_t>& indices() const { return indices_; }

 private:
  // Vertices are shared only where position and normal are both equal (within one flat face).
  uint16_t vertex_index(const Vertex& v) {
    const std::array<float, 6> key = {v.position.x, v.position.y, v.position.z,
                                      v.normal.x,   v.normal.y,   v.normal.z};
    const auto found = lookup_.find(key);
    if (found != lookup_.end()) return found->second;
    if (vertices_.size() >= 65535) throw std::runtime_error("too many vertices for 16-bit indices");
    const auto index = static_cast<uint16_t>(vertices_.size());
    vertices_.push_back(v);
    lookup_.emplace(key, index);
    return index;
  }

  std::vector<Vertex> vertices_;
  std::vector<uint16_t> indices_;
  std::map<std::array<float, 6>, uint16_t> lookup_;
};

using Model = std::array<Primitive, kMaterialCount>;

// Quad a-b-c-d (in order around its edge) as two triangles facing `outward`.
void add_quad(Primitive& prim, const dvec3& a, const dvec3& b, const dvec3& c, const dvec3& d,
              const dvec3& outward) {
  prim.add_triangle(a, b, c, outward);
  prim.add_triangle(a, c, d, outward);
}

// -------------------------------------------------------------------------------------------------
// Lofting: a part is a sequence of convex cross-sections joined by quads.

struct Section {
  std::vector<dvec3> points;  // around the section, in either direction
  dvec3 centre;               // a point inside the section; faces are turned to face away from it
};

// Edge e of a section runs from point e to point e+1. `closed`: the last point joins the first.
using EdgeMaterial = std::function<Material(size_t span, size_t edge)>;

void loft(Model& model, const std::vector<Section>& sections, bool closed,
          const EdgeMaterial& material) {
  for (size_t s = 0; s + 1 < sections.size(); ++s) {
    const Section& s0 = sections[s];
    const Section& s1 = sections[s + 1];
    const size_t n = s0.points.size();
    const size_t edges = closed ? n : n - 1;
    const dvec3 axis = 0.5 * (s0.centre + s1.centre);
    for (size_t e = 0; e < edges; ++e) {
      const size_t f = (e + 1) % n;
      const dvec3 &a = s0.points[e], &b = s0.points[f], &c = s1.points[f], &d = s1.points[e];
      add_quad(model[material(s, e)], a, b, c, d, 0.25 * (a + b + c + d) - axis);
    }
  }
}

// Closes a section with a fan from its centre, facing `outward`.
void cap(Model& model, const Section& section, const dvec3& outward,
         const std::function<Material(size_t edge)>& material) {
  const size_t n = section.points.size();
  for (size_t e = 0; e < n; ++e) {
    model[material(e)].add_triangle(section.centre, section.points[e], section.points[(e + 1) % n],
                                    outward);
  }
}

// Ellipse in the plane z = const. Closed: `segments` points all round, starting at +X and going
// towards +Y, so points 0..segments/2 are the upper half. Open (canopy): segments+1 points over the
// upper half.
Section ellipse_section(double z, double half_width, double half_height, double centre_y,
                        int segments, bool upper_half_only) {
  Section section;
  section.centre = {0.0, centre_y, z};
  const int count = upper_half_only ? segments + 1 : segments;
  const double step = (upper_half_only ? kPi : 2.0 * kPi) / segments;
  for (int k = 0; k < count; ++k) {
    const double angle = k * step;
    section.points.push_back(
        {half_width * std::cos(angle), centre_y + half_height * std::sin(angle), z});
  }
  return section;
}

// An aerofoil: points (fraction of chord from the leading edge, fraction of thickness), convex,
// going from the leading edge over the upper side to the trailing edge and back along the lower
// side.
struct Aerofoil {
  std::vector<dvec2> points;
  std::vector<bool> upper_edge;  // edge e (point e to e+1) belongs to the upper side
};

// A cambered wing section and a symmetric one for the tail surfaces. The trailing edge keeps a
// small thickness so no face is degenerate.
const Aerofoil& wing_aerofoil() {
  static const Aerofoil a = {{{0.0, 0.0},
                              {0.08, 0.45},
                              {0.35, 0.55},
                              {1.0, 0.06},
                              {1.0, -0.06},
                              {0.35, -0.30},
                              {0.08, -0.25}},
                             {true, true, true, true, false, false, false}};
  return a;
}
const Aerofoil& tail_aerofoil() {
  static const Aerofoil a = {
      {{0.0, 0.0}, {0.1, 0.5}, {0.4, 0.5}, {1.0, 0.08}, {1.0, -0.08}, {0.4, -0.5}, {0.1, -0.5}},
      {true, true, true, true, false, false, false}};
  return a;
}

// Places an aerofoil with its leading edge at `leading_edge`, the chord running to -Z (backwards)
// and the thickness along `thickness_axis` (+Y for wings, +X for the fin).
Section aerofoil_section(const Aerofoil& aerofoil, const dvec3& leading_edge, double chord,
                         double thickness, const dvec3& thickness_axis) {
  Section section;
  section.centre = dvec3(0.0);
  for (const dvec2& p : aerofoil.points) {
    const dvec3 q =
        leading_edge + dvec3(0.0, 0.0, -p.x * chord) + thickness_axis * (p.y * thickness);
    section.points.push_back(q);
    section.centre += q;
  }
  section.centre /= static_cast<double>(aerofoil.points.size());  // inside: the aerofoil is convex
  return section;
}

const dvec3 kUnitX(1.0, 0.0, 0.0);
const dvec3 kUnitY(0.0, 1.0, 0.0);
const dvec3 kUnitZ(0.0, 0.0, 1.0);

Material upper_or_lower(bool upper) { return upper ? kUpper : kLower; }

// -------------------------------------------------------------------------------------------------
// The parts.

constexpr int kFuselageSegments = 16;  // must be even: the upper half is light, the lower half dark

void add_fuselage(Model& model) {
  struct Station {
    double z, half_width, half_height, centre_y;
  };
  // Nose (behind the spinner) to tail; the tail cone rises so the tail surfaces sit high.
  const Station stations[] = {
      {0.40, 0.066, 0.066, 0.000},  {0.32, 0.080, 0.082, 0.000},  {0.18, 0.088, 0.092, 0.002},
      {0.00, 0.086, 0.090, 0.005},  {-0.15, 0.070, 0.075, 0.012}, {-0.32, 0.045, 0.052, 0.022},
      {-0.50, 0.016, 0.022, 0.030},
  };
  std::vector<Section> sections;
  for (const Station& s : stations) {
    sections.push_back(
        ellipse_section(s.z, s.half_width, s.half_height, s.centre_y, kFuselageSegments, false));
  }
  const auto by_half = [](size_t edge) { return upper_or_lower(edge < kFuselageSegments / 2); };
  loft(model, sections, true, [&](size_t, size_t edge) { return by_half(edge); });
  cap(model, sections.front(), kUnitZ, by_half);
  cap(model, sections.back(), -kUnitZ, by_half);
}

// Bubble canopy: upper halves of ellipses whose ends sink into the fuselage, so it needs no end
// caps and no bottom.
void add_canopy(Model& model) {
  constexpr double kBaseY = 0.045;  // below the fuselage surface everywhere along the canopy
  struct Station {
    double z, half_width, height;
  };
  const Station stations[] = {
      {0.17, 0.030, 0.045},  {0.10, 0.052, 0.095},  {-0.02, 0.055, 0.100},
      {-0.14, 0.040, 0.060}, {-0.22, 0.025, 0.030},
  };
  std::vector<Section> sections;
  for (const Station& s : stations) {
    sections.push_back(ellipse_section(s.z, s.half_width, s.height, kBaseY, 8, true));
  }
  loft(model, sections, false, [](size_t, size_t) { return kCanopy; });
}

// Low wing with dihedral, tapered, one piece from tip to tip through the fuselage. The outer 0.06
// of each wing is the navigation light colour: red on the left wing (+X), green on the right wing
// (-X); the right wing also carries a dark band, top and bottom, so that the two wings differ in
// more than red and green.
void add_wings(Model& model) {
  constexpr double kHalfSpan = 0.55;
  constexpr double kLightStart = 0.49;
  const auto section_at = [&](double x) {
    const double u = std::abs(x) / kHalfSpan;  // 0 at the root, 1 at the tip
    const double chord = 0.28 + (0.15 - 0.28) * u;
    const double leading_z = 0.20 + (0.15 - 0.20) * u;
    const double y = -0.045 + 0.05 * u;  // about 5 degrees of dihedral
    const double thickness = 0.045 + (0.025 - 0.045) * u;
    return aerofoil_section(wing_aerofoil(), {x, y, leading_z}, chord, thickness, kUnitY);
  };
  constexpr double kBandFrom = 0.29, kBandTo = 0.37;
  // The wing is ruled between its tip and root sections, so the extra sections of the band lie on
  // the same surface.
  const std::vector<Section> sections = {section_at(kHalfSpan), section_at(kLightStart),
                                         section_at(0.0),       section_at(-kBandFrom),
                                         section_at(-kBandTo),  section_at(-kLightStart),
                                         section_at(-kHalfSpan)};
  const size_t last_span = sections.size() - 2, band_span = 3;
  loft(model, sections, true, [&](size_t span, size_t edge) {
    if (span == 0) return kNavRed;
    if (span == last_span) return kNavGreen;
    if (span == band_span) return kStripe;
    return upper_or_lower(wing_aerofoil().upper_edge[edge]);
  });
  cap(model, sections.front(), kUnitX, [](size_t) { return kNavRed; });
  cap(model, sections.back(), -kUnitX, [](size_t) { return kNavGreen; });
}

// Horizontal stabiliser, through the tail cone.
void add_tailplane(Model& model) {
  constexpr double kHalfSpan = 0.21;
  const auto section_at = [&](double x) {
    const double u = std::abs(x) / kHalfSpan;
    const double chord = 0.14 + (0.08 - 0.14) * u;
    const double leading_z = -0.34 + (-0.40 + 0.34) * u;  // trailing edge stays at z = -0.48
    const double thickness = 0.018 + (0.010 - 0.018) * u;
    return aerofoil_section(tail_aerofoil(), {x, 0.03, leading_z}, chord, thickness, kUnitY);
  };
  const std::vector<Section> sections = {section_at(kHalfSpan), section_at(0.0),
                                         section_at(-kHalfSpan)};
  loft(model, sections, true,
       [](size_t, size_t edge) { return upper_or_lower(tail_aerofoil().upper_edge[edge]); });
  cap(model, sections.front(), kUnitX, [](size_t) { return kUpper; });
  cap(model, sections.back(), -kUnitX, [](size_t) { return kUpper; });
}

// Vertical fin, rising from inside the tail cone; its trailing edge reaches just past the tail so
// the two do not share a plane.
void add_fin(Model& model) {
  constexpr double kRootY = 0.02;
  constexpr double kTipY = 0.24;
  const Section root = aerofoil_section(tail_aerofoil(), {0.0, kRootY, -0.30}, 0.21, 0.022, kUnitX);
  const Section tip = aerofoil_section(tail_aerofoil(), {0.0, kTipY, -0.43}, 0.08, 0.012, kUnitX);
  loft(model, {root, tip}, true, [](size_t, size_t) { return kUpper; });
  cap(model, tip, kUnitY, [](size_t) { return kUpper; });
  // The root is inside the tail cone except for a sliver behind it.
  cap(model, root, -kUnitY, [](size_t) { return kUpper; });
}

// Spinner (a rounded cone on the nose) and three blades, all yellow.
void add_propeller(Model& model) {
  constexpr int kSegments = 12;
  constexpr double kApexZ = 0.52;
  Primitive& yellow = model[kPropeller];
  // The spinner's base sits just behind the fuselage's nose cap, so it needs no back.
  const Section base = ellipse_section(0.395, 0.060, 0.060, 0.0, kSegments, false);
  const Section middle = ellipse_section(0.460, 0.048, 0.048, 0.0, kSegments, false);
  loft(model, {base, middle}, true, [](size_t, size_t) { return kPropeller; });
  const dvec3 apex = {0.0, 0.0, kApexZ};
  const dvec3 inside = {0.0, 0.0, 0.44};  // on the axis, behind the cone
  for (size_t e = 0; e < middle.points.size(); ++e) {
    const dvec3& a = middle.points[e];
    const dvec3& b = middle.points[(e + 1) % middle.points.size()];
    yellow.add_triangle(a, b, apex, (a + b + apex) / 3.0 - inside);
  }

  // Each blade is a tapered box from inside the spinner outwards, turned 25 degrees about its own
  // length (the blade pitch) so it reads as a propeller from the side too.
  constexpr double kHubZ = 0.43;
  constexpr double kRootRadius = 0.03, kTipRadius = 0.21;
  constexpr double kPitch = 25.0 * kPi / 180.0;
  for (int blade = 0; blade < 3; ++blade) {
    const double angle = kPi / 2.0 + blade * 2.0 * kPi / 3.0;  // first blade straight up
    const dvec3 radial = {std::cos(angle), std::sin(angle), 0.0};
    const dvec3 tangent = {-radial.y, radial.x, 0.0};
    const dvec3 width = std::cos(kPitch) * tangent + std::sin(kPitch) * kUnitZ;
    const dvec3 thick = glm::cross(radial, width);
    // Corners c[end][width side][thickness side]; end 0 is the root, 1 the tip.
    constexpr double kHalfWidth[2] = {0.022, 0.016};
    constexpr double kHalfThickness = 0.006;
    dvec3 c[2][2][2];
    for (int end = 0; end < 2; ++end) {
      const double r = end == 0 ? kRootRadius : kTipRadius;
      for (int sw = 0; sw < 2; ++sw) {
        for (int st = 0; st < 2; ++st) {
          c[end][sw][st] = dvec3(0.0, 0.0, kHubZ) + radial * r +
                           width * ((2 * sw - 1) * kHalfWidth[end]) +
                           thick * ((2 * st - 1) * kHalfThickness);
        }
      }
    }
    const dvec3 centre = dvec3(0.0, 0.0, kHubZ) + radial * (0.5 * (kRootRadius + kTipRadius));
    const auto face = [&](const dvec3& a, const dvec3& b, const dvec3& cc, const dvec3& d) {
      add_quad(yellow, a, b, cc, d, 0.25 * (a + b + cc + d) - centre);
    };
    for (int end = 0; end < 2; ++end) face(c[end][0][0], c[end][1][0], c[end][1][1], c[end][0][1]);
    for (int sw = 0; sw < 2; ++sw) face(c[0][sw][0], c[1][sw][0], c[1][sw][1], c[0][sw][1]);
    for (int st = 0; st < 2; ++st) face(c[0][0][st], c[1][0][st], c[1][1][st], c[0][1][st]);
  }
}

Model build_aircraft() {
  Model model;
  add_fuselage(model);
  add_canopy(model);
  add_wings(model);
  add_tailplane(model);
  add_fin(model);
  add_propeller(model);
  return model;
}

// -------------------------------------------------------------------------------------------------
// glTF binary output. All numbers little-endian, whatever the host.

class ByteWriter {
 public:
  void u16(uint16_t v) {
    bytes.push_back(static_cast<uint8_t>(v & 0xFF));
    bytes.push_back(static_cast<uint8_t>(v >> 8));
  }
  void u32(uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) bytes.push_back(static_cast<uint8_t>(v >> shift));
  }
  void f32(float v) {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void pad_to4(uint8_t fill) {
    while (bytes.size() % 4 != 0) bytes.push_back(fill);
  }
  std::vector<uint8_t> bytes;
};

constexpr uint32_t kArrayBuffer = 34962;
constexpr uint32_t kElementArrayBuffer = 34963;
constexpr uint32_t kFloat = 5126;
constexpr uint32_t kUnsignedShort = 5123;
constexpr uint32_t kTriangles = 4;

using Json = nlohmann::ordered_json;

// Appends one bufferView (4-byte aligned) holding what `write` puts into `bin`; returns its index.
size_t add_buffer_view(Json& gltf, ByteWriter& bin, uint32_t target,
                       const std::function<void(ByteWriter&)>& write) {
  bin.pad_to4(0);
  const size_t offset = bin.bytes.size();
  write(bin);
  gltf["bufferViews"].push_back({{"buffer", 0},
                                 {"byteOffset", offset},
                                 {"byteLength", bin.bytes.size() - offset},
                                 {"target", target}});
  return gltf["bufferViews"].size() - 1;
}

size_t add_vec3_accessor(Json& gltf, ByteWriter& bin, const std::vector<Vertex>& vertices,
                         bool normals) {
  const size_t view = add_buffer_view(gltf, bin, kArrayBuffer, [&](ByteWriter& w) {
    for (const Vertex& v : vertices) {
      const glm::vec3& p = normals ? v.normal : v.position;
      w.f32(p.x);
      w.f32(p.y);
      w.f32(p.z);
    }
  });
  Json accessor = {{"bufferView", view},
                   {"componentType", kFloat},
                   {"count", vertices.size()},
                   {"type", "VEC3"}};
  if (!normals) {  // POSITION requires min and max; floats widen to doubles exactly
    glm::vec3 lo = vertices.front().position, hi = lo;
    for (const Vertex& v : vertices) {
      lo = glm::min(lo, v.position);
      hi = glm::max(hi, v.position);
    }
    accessor["min"] = {double(lo.x), double(lo.y), double(lo.z)};
    accessor["max"] = {double(hi.x), double(hi.y), double(hi.z)};
  }
  gltf["accessors"].push_back(accessor);
  return gltf["accessors"].size() - 1;
}

size_t add_index_accessor(Json& gltf, ByteWriter& bin, const std::vector<uint16_t>& indices) {
  const size_t view = add_buffer_view(gltf, bin, kElementArrayBuffer, [&](ByteWriter& w) {
    for (uint16_t i : indices) w.u16(i);
  });
  gltf["accessors"].push_back({{"bufferView", view},
                               {"componentType", kUnsignedShort},
                               {"count", indices.size()},
                               {"type", "SCALAR"}});
  return gltf["accessors"].size() - 1;
}

std::vector<uint8_t> to_glb(const Model& model) {
  Json gltf;
  gltf["asset"] = {{"generator", "gimbal-demo make_aircraft"}, {"version", "2.0"}};
  gltf["scene"] = 0;
  gltf["scenes"] = Json::array({{{"name", "aircraft"}, {"nodes", {0}}}});
  gltf["nodes"] = Json::array({{{"name", "aircraft"}, {"mesh", 0}}});

  ByteWriter bin;
  Json primitives = Json::array();
  for (int m = 0; m < kMaterialCount; ++m) {
    const Primitive& prim = model[m];
    if (prim.indices().empty())
      throw std::runtime_error("no triangles for material " + std::to_string(m));
    const size_t position = add_vec3_accessor(gltf, bin, prim.vertices(), false);
    const size_t normal = add_vec3_accessor(gltf, bin, prim.vertices(), true);
    const size_t indices = add_index_accessor(gltf, bin, prim.indices());
    primitives.push_back({{"attributes", {{"POSITION", position}, {"NORMAL", normal}}},
                          {"indices", indices},
                          {"material", m},
                          {"mode", kTriangles}});
    const MaterialDef& def = kMaterials[m];
    gltf["materials"].push_back({{"name", def.name},
                                 {"pbrMetallicRoughness",
                                  {{"baseColorFactor", {def.r, def.g, def.b, 1.0}},
                                   {"metallicFactor", 0.0},
                                   {"roughnessFactor", kRoughness}}}});
  }
  bin.pad_to4(0);
  gltf["meshes"] = Json::array({{{"name", "aircraft"}, {"primitives", primitives}}});
  gltf["buffers"] = Json::array({{{"byteLength", bin.bytes.size()}}});

  // GLB container: 12-byte header, JSON chunk padded with spaces, BIN chunk padded with zeros.
  ByteWriter json;
  for (char ch : gltf.dump()) json.bytes.push_back(static_cast<uint8_t>(ch));
  json.pad_to4(' ');
  ByteWriter glb;
  const size_t total = 12 + 8 + json.bytes.size() + 8 + bin.bytes.size();
  glb.u32(0x46546C67);  // "glTF"
  glb.u32(2);
  glb.u32(static_cast<uint32_t>(total));
  glb.u32(static_cast<uint32_t>(json.bytes.size()));
  glb.u32(0x4E4F534A);  // "JSON"
  glb.bytes.insert(glb.bytes.end(), json.bytes.begin(), json.bytes.end());
  glb.u32(static_cast<uint32_t>(bin.bytes.size()));
  glb.u32(0x004E4942);  // "BIN\0"
  glb.bytes.insert(glb.bytes.end(), bin.bytes.begin(), bin.bytes.end());
  return glb.bytes;
}

size_t triangle_count(const Model& model) {
  size_t count = 0;
  for (const Primitive& prim : model) count += prim.indices().size() / 3;
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.glb\n", argv[0]);
    return 2;
  }
  try {
    const Model model = build_aircraft();
    const std::vector<uint8_t> glb = to_glb(model);
    std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(glb.data()), static_cast<std::streamsize>(glb.size()));
    out.close();
    if (!out) {
      std::fprintf(stderr, "make_aircraft: cannot write %s\n", argv[1]);
      return 1;
    }
    std::printf("make_aircraft: wrote %s (%zu triangles, %zu bytes)\n", argv[1],
                triangle_count(model), glb.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_aircraft: %s\n", e.what());
    return 1;
  }
  return 0;
}
