// A UV sphere of about N triangles as a glTF binary, for the scale benchmark: positions (float
// VEC3), u32 indices, optionally normals; one mesh, one node, no material.
//
//   bench_make_sphere --triangles N [--normals] OUT.glb
//
// Rings run pole to pole and segments around; the poles are fans, so a sphere of R rings and
// S = 2R segments has 2 S (R - 1) triangles and (R + 1) (S + 1) vertices (seam and pole vertices
// repeat, as in most exported meshes). Prints "triangles T vertices V bytes B".
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Mesh {
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;
};

Mesh make_sphere(int rings, bool normals) {
  const int segments = 2 * rings;
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    const double phi = kPi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double t = 2 * kPi * j / segments;
      const float n[3] = {static_cast<float>(std::sin(phi) * std::cos(t)),
                          static_cast<float>(std::cos(phi)),
                          static_cast<float>(std::sin(phi) * std::sin(t))};
      m.positions.insert(m.positions.end(), n, n + 3);
      if (normals) m.normals.insert(m.normals.end(), n, n + 3);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
      const std::uint32_t b = a + 1, c = a + row + 1, d = a + row;
      // Counter-clockwise seen from outside; the pole rows are fans (one triangle a quad).
      if (i != 0) m.indices.insert(m.indices.end(), {a, b, c});
      if (i != rings - 1) m.indices.insert(m.indices.end(), {a, c, d});
    }
  return m;
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

template <typename T>
void append(std::string& bin, const std::vector<T>& v) {
  bin.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

std::string json_for(const Mesh& m, std::size_t vertices) {
  const std::size_t pos_bytes = m.positions.size() * 4, nrm_bytes = m.normals.size() * 4,
                    idx_bytes = m.indices.size() * 4;
  const bool normals = !m.normals.empty();
  std::string views =
      "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + std::to_string(pos_bytes) +
      ",\"target\":34962},{\"buffer\":0,\"byteOffset\":" + std::to_string(pos_bytes + nrm_bytes) +
      ",\"byteLength\":" + std::to_string(idx_bytes) + ",\"target\":34963}";
  if (normals)
    views += ",{\"buffer\":0,\"byteOffset\":" + std::to_string(pos_bytes) +
             ",\"byteLength\":" + std::to_string(nrm_bytes) + ",\"target\":34962}";
  std::string accessors =
      "{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(vertices) +
      ",\"type\":\"VEC3\",\"min\":[-1,-1,-1],\"max\":[1,1,1]},"
      "{\"bufferView\":1,\"componentType\":5125,\"count\":" +
      std::to_string(m.indices.size()) + ",\"type\":\"SCALAR\"}";
  if (normals)
    accessors += ",{\"bufferView\":2,\"componentType\":5126,\"count\":" + std::to_string(vertices) +
                 ",\"type\":\"VEC3\"}";
  return "{\"asset\":{\"version\":\"2.0\",\"generator\":\"bench_make_sphere\"},\"scene\":0,"
         "\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],\"meshes\":[{\"primitives\":[{"
         "\"attributes\":{\"POSITION\":0" +
         std::string(normals ? ",\"NORMAL\":2" : "") +
         "},\"indices\":1}]}],\"buffers\":[{\"byteLength\":" +
         std::to_string(pos_bytes + nrm_bytes + idx_bytes) + "}],\"bufferViews\":[" + views +
         "],\"accessors\":[" + accessors + "]}";
}

}  // namespace

int main(int argc, char** argv) {
  long triangles = 0;
  bool normals = false;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--triangles" && i + 1 < argc) triangles = std::atol(argv[++i]);
    else if (a == "--normals") normals = true;
    else out = a;
  }
  if (triangles < 8 || triangles > 20'000'000 || out.empty()) {
    std::fprintf(stderr, "usage: bench_make_sphere --triangles N (8..2e7) [--normals] OUT.glb\n");
    return 2;
  }
  // 2 S (R - 1) with S = 2R: 4 R (R - 1) ~ N.
  const int rings = std::max(2, static_cast<int>(std::lround(0.5 + std::sqrt(triangles / 4.0))));
  const Mesh m = make_sphere(rings, normals);
  const std::size_t vertices = m.positions.size() / 3;

  std::string bin;
  append(bin, m.positions);
  append(bin, m.normals);
  append(bin, m.indices);
  std::string json = json_for(m, vertices);
  while (json.size() % 4) json.push_back(' ');
  while (bin.size() % 4) bin.push_back('\0');
  std::string glb;
  put_u32(glb, 0x46546C67);  // "glTF"
  put_u32(glb, 2);
  put_u32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put_u32(glb, static_cast<std::uint32_t>(json.size()));
  put_u32(glb, 0x4E4F534A);  // "JSON"
  glb += json;
  put_u32(glb, static_cast<std::uint32_t>(bin.size()));
  put_u32(glb, 0x004E4942);  // "BIN\0"
  glb += bin;

  FILE* f = std::fopen(out.c_str(), "wb");
  if (!f || std::fwrite(glb.data(), 1, glb.size(), f) != glb.size() || std::fclose(f) != 0) {
    std::fprintf(stderr, "bench_make_sphere: cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("triangles %zu vertices %zu bytes %zu\n", m.indices.size() / 3, vertices, glb.size());
  return 0;
}
