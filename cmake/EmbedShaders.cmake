# cmake -DOUT=file.cpp -DSHADERS="a.vert|b.frag" -P EmbedShaders.cmake
# Writes each GLSL file as a C++ raw string gd::shaders::<name>_<stage> (e.g. mesh_vert), so the
# binary needs no shader files at run time while the shaders stay ordinary files in shaders/.
string(REPLACE "|" ";" SHADERS "${SHADERS}")
set(body "// Generated from shaders/ by cmake/EmbedShaders.cmake. Do not edit.\nnamespace gd::shaders {\n")
foreach(path IN LISTS SHADERS)
  get_filename_component(name ${path} NAME)
  string(REPLACE "." "_" var ${name})
  file(READ ${path} text)
  string(APPEND body "extern const char* const ${var};\nconst char* const ${var} = R\"glsl(${text})glsl\";\n")
endforeach()
string(APPEND body "}  // namespace gd::shaders\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
