// Which URIs in a glTF file we follow. A model may only use data it carries (base64 `data:` URIs,
// the GLB BIN chunk) and files in its own folder or below it. Everything else (absolute paths,
// `..`, backslashes, http:, file:, any other scheme) is refused before anything touches the
// filesystem, so a downloaded model cannot make the demo read /etc/passwd or ~/.ssh/id_rsa, nor
// fetch anything.
#pragma once

#include <cstddef>
#include <string>

namespace gd::asset {

enum class UriKind { kData, kRelativeFile };

struct UriDecision {
  bool allowed = false;
  UriKind kind = UriKind::kRelativeFile;
  std::string path;  // kRelativeFile: the decoded relative path (what tinygltf will look up)
  std::string why;   // when refused: the reason, one line
};

// Decides about one `uri` from buffers[] or images[].
UriDecision check_uri(const std::string& uri);

// True when `path` (already URL-decoded) is a relative path that stays inside its base folder: not
// empty, no NUL, no backslash, not absolute, no ':' (drive letters, smuggled schemes), no `..`
// segment. On false, *why says which rule it broke.
bool is_confined_relative_path(const std::string& path, std::string* why);

// The percent-decoding tinygltf applies before it looks a file up (dlib's urldecode: "%XX" -> byte
// and
// '+' -> ' '). We must check the decoded path, because "%2e%2e/x" is "../x" by the time it is
// opened.
std::string url_decode_like_tinygltf(const std::string& uri);

// True for the `data:` prefixes tinygltf decodes ("data:<mime>;base64,"). Another data: URI would
// be taken by tinygltf as a file name, so we refuse it with a clear message instead.
bool is_supported_data_uri(const std::string& uri);

// The number of bytes tinygltf's base64 decoder will produce from a supported data: URI (it stops
// at the first '=' or non-base64 character). Lets us compare with byteLength before tinygltf
// decodes.
std::size_t data_uri_decoded_size(const std::string& uri);

}  // namespace gd::asset
