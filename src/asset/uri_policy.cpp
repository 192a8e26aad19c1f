// URI policy (see uri_policy.h for why). Pure string logic, no filesystem access: confined_fs.cpp
// enforces the same rules again at the moment tinygltf asks to open a file.
#include "asset/uri_policy.h"

#include <cctype>
#include <cstddef>

#include "asset/problem.h"

namespace gd::asset {

namespace {

// The exact prefixes tinygltf 2.7's IsDataURI()/DecodeDataURI() understand (case-sensitive).
constexpr const char* kDataPrefixes[] = {
    "data:application/octet-stream;base64,",
    "data:application/gltf-buffer;base64,",
    "data:image/jpeg;base64,",
    "data:image/png;base64,",
    "data:image/bmp;base64,",
    "data:image/gif;base64,",
    "data:text/plain;base64,",
};

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

bool starts_with_nocase(const std::string& s, const std::string& prefix) {
  if (s.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[i])) !=
        std::tolower(static_cast<unsigned char>(prefix[i])))
      return false;
  }
  return true;
}

// RFC 3986: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":". Returns the scheme with its
// colon
// ("http:"), or "" when the URI has none.
std::string uri_scheme(const std::string& uri) {
  if (uri.empty() || !std::isalpha(static_cast<unsigned char>(uri[0]))) return std::string();
  for (std::size_t i = 1; i < uri.size(); ++i) {
    const auto c = static_cast<unsigned char>(uri[i]);
    if (c == ':') return uri.substr(0, i + 1);
    if (!std::isalnum(c) && c != '+' && c != '-' && c != '.') return std::string();
  }
  return std::string();
}

int hex_value(unsigned char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return 0;  // dlib's from_hex() maps any other character to 0 too
}

}  // namespace

bool is_supported_data_uri(const std::string& uri) {
  for (const char* prefix : kDataPrefixes) {
    if (starts_with(uri, prefix)) return true;
  }
  return false;
}

std::size_t data_uri_decoded_size(const std::string& uri) {
  const std::size_t comma = uri.find(',');
  if (comma == std::string::npos) return 0;
  std::size_t k = 0;
  for (std::size_t i = comma + 1; i < uri.size(); ++i, ++k) {
    const auto c = static_cast<unsigned char>(uri[i]);
    if (!(std::isalnum(c) || c == '+' || c == '/')) break;
  }
  // Every 4 characters give 3 bytes; a tail of r > 1 characters gives r - 1 more.
  return k / 4 * 3 + (k % 4 > 1 ? k % 4 - 1 : 0);
}

std::string url_decode_like_tinygltf(const std::string& uri) {
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const char c = uri[i];
    if (c == '+') {
      out += ' ';
    } else if (c == '%' && uri.size() > i + 2) {
      const int hi = hex_value(static_cast<unsigned char>(uri[i + 1]));
      const int lo = hex_value(static_cast<unsigned char>(uri[i + 2]));
      out += static_cast<char>((hi << 4) | lo);
      i += 2;
    } else {
      out += c;
    }
  }
  return out;
}

bool is_confined_relative_path(const std::string& path, std::string* why) {
  auto refuse = [why](const char* reason) {
    if (why) *why = reason;
    return false;
  };
  if (path.empty()) return refuse("empty path");
  if (path.find('\0') != std::string::npos) return refuse("NUL byte in path");
  if (path.find('\\') != std::string::npos) return refuse("backslash in path");
  if (path[0] == '/') return refuse("absolute path");
  if (path.find(':') != std::string::npos) return refuse("':' in path (drive letter or scheme)");
  std::size_t start = 0;
  while (start <= path.size()) {
    std::size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    if (path.compare(start, end - start, "..") == 0) return refuse("'..' segment in path");
    start = end + 1;
  }
  return true;
}

UriDecision check_uri(const std::string& uri) {
  UriDecision d;
  if (uri.empty()) {
    d.why = "empty URI";
    return d;
  }
  if (starts_with_nocase(uri, "data:")) {
    if (!is_supported_data_uri(uri)) {
      d.why = "unsupported data: URI " + quoted(uri.substr(0, uri.find(','))) +
              " (only base64 with application/octet-stream, application/gltf-buffer, image/png or "
              "image/jpeg)";
      return d;
    }
    d.allowed = true;
    d.kind = UriKind::kData;
    return d;
  }
  const std::string scheme = uri_scheme(uri);
  if (!scheme.empty()) {
    d.why = "URI scheme " + quoted(scheme) +
            " is not allowed (only data: URIs and relative paths inside the model's folder)";
    return d;
  }
  d.path = url_decode_like_tinygltf(uri);
  std::string why;
  if (!is_confined_relative_path(d.path, &why)) {
    d.why = "URI " + quoted(uri) + " leaves the model's folder: " + why;
    return d;
  }
  d.allowed = true;
  d.kind = UriKind::kRelativeFile;
  return d;
}

}  // namespace gd::asset
