// A small deterministic fuzz run inside the unit tests: thousands of mutated valid files (random
// bytes changed, inserted, deleted, truncated; JSON values replaced by hostile ones). Each load
// must either succeed with a model that keeps every invariant or throw one one-line LoadError:
// never crash, hang, or (under -fsanitize=address,undefined) touch memory it should not.
#include <random>

#include <gtest/gtest.h>

#include "asset/gltf_loader.h"
#include "asset_test_support.h"

namespace gd::test {
namespace {

// Per test; about 0.1 ms a load here, some 10 times that under the sanitizers.
constexpr int kRuns = 10000;

// Returns "" when loading `data` behaved.
std::string try_load(const Bytes& data) {
  try {
    const gd::Model m = gd::load_model_from_memory(data.data(), data.size(), "fuzz", "");
    return check_model_invariants(m);
  } catch (const gd::LoadError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz: ", 0) != 0 || what.find('\n') != std::string::npos)
      return "bad message: " + what;
    if (what.rfind("fuzz: internal error", 0) == 0) return "internal error: " + what;
    return std::string();
  } catch (...) {
    return "threw something other than LoadError";
  }
}

Bytes mutate_bytes(Bytes b, std::mt19937& rng) {
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !b.empty(); ++e) {
    const std::size_t at = rng() % b.size();
    switch (rng() % 5) {
      case 0: b[at] = static_cast<unsigned char>(rng()); break;
      case 1: b[at] ^= static_cast<unsigned char>(1u << (rng() % 8)); break;
      case 2:
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), static_cast<unsigned char>(rng()));
        break;
      case 3: b.erase(b.begin() + static_cast<std::ptrdiff_t>(at)); break;
      case 4: b.resize(at); break;
    }
  }
  return b;
}

// Every value in the tree, as JSON pointers.
void collect(const Json& j, const Json::json_pointer& here, std::vector<Json::json_pointer>& out) {
  out.push_back(here);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collect(it.value(), here / it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect(j[i], here / i, out);
  }
}

Json hostile_value(std::mt19937& rng) {
  switch (rng() % 14) {
    case 0: return -1;
    case 1: return 0;
    case 2: return 1;
    case 3: return 2;
    case 4: return 7;
    case 5: return 2147483647;
    case 6: return 4294967296ULL;
    case 7: return 4611686018427387904ULL;
    case 8: return -2147483648LL;
    case 9: return 0.5;
    case 10: return 1e300;
    case 11: return "x";
    case 12: return Json::array();
    default: return Json::object();
  }
}

Json mutate_json(Json j, std::mt19937& rng) {
  const int edits = 1 + static_cast<int>(rng() % 3);
  for (int e = 0; e < edits; ++e) {
    std::vector<Json::json_pointer> all;
    collect(j, Json::json_pointer(), all);
    const Json::json_pointer p = all[rng() % all.size()];
    if (p.empty()) continue;
    if (rng() % 4 == 0) {
      Json& parent = j[p.parent_pointer()];
      if (parent.is_object()) parent.erase(p.back());
    } else {
      j[p] = hostile_value(rng);
    }
  }
  return j;
}

// The seeds' own samples: the tetrahedron (as .gltf and .glb) and a textured variant.
std::vector<std::pair<Json, Bytes>> seeds() {
  return {{tetra_json(), Bytes()},
          {tetra_json(""), tetra_bin()},
          {tetra_textured_json(data_uri(tetra_uv_bin()),
                               "data:image/png;base64," + base64(make_png(3, 3, 3))),
           Bytes()}};
}

Bytes encode(const Json& j, const Bytes& bin) {
  return bin.empty() ? to_bytes(j.dump()) : make_glb(j, bin);
}

TEST(Mutation, RandomBytes) {
  std::mt19937 rng(12345);
  const auto s = seeds();
  int failures = 0;
  for (int i = 0; i < kRuns && failures < 5; ++i) {
    const auto& [j, bin] = s[static_cast<std::size_t>(i) % s.size()];
    const std::string r = try_load(mutate_bytes(encode(j, bin), rng));
    if (!r.empty()) {
      ADD_FAILURE() << "mutation " << i << ": " << r;
      ++failures;
    }
  }
}

TEST(Mutation, HostileJsonValues) {
  std::mt19937 rng(6789);
  const auto s = seeds();
  int failures = 0, loaded = 0;
  for (int i = 0; i < kRuns && failures < 5; ++i) {
    const auto& [j, bin] = s[static_cast<std::size_t>(i) % s.size()];
    const Bytes data = encode(mutate_json(j, rng), bin);
    const std::string r = try_load(data);
    if (!r.empty()) {
      ADD_FAILURE() << "mutation " << i << ": " << r << "\n"
                    << std::string(data.begin(), data.end()).substr(0, 2000);
      ++failures;
    }
    try {
      gd::load_model_from_memory(data.data(), data.size(), "fuzz", "");
      ++loaded;
    } catch (const gd::LoadError&) {
    }
  }
  // Some mutations are harmless (a name, an unused value): the run reaches the building code too.
  EXPECT_GT(loaded, 50);
}

}  // namespace
}  // namespace gd::test
