// Checking for GL errors. Both need a current context with GL loaded (create_headless_context does
// that), and report on that context only.
#pragma once

#include <string>

namespace gd {

// Throws std::runtime_error("GL error GL_INVALID_ENUM after WHERE") if glGetError() reports any
// error; all pending errors are drained and listed ("GL_INVALID_ENUM, GL_INVALID_VALUE"). When
// debug output is on and has recorded an error since the last check, its message is appended.
void gl_check(const char* where);

// "GL_INVALID_ENUM" etc.; "GL error 0xNNNN" for a code it does not know.
std::string gl_error_name(unsigned int error);

// Installs a KHR_debug callback (synchronous, notifications off) that records every
// GL_DEBUG_TYPE_ERROR message; with `fatal` it also prints the message and aborts, so a debugger
// stops at the failing call. Returns false, installing nothing, where KHR_debug is absent.
bool enable_gl_debug_output(bool fatal);

// GIMBAL_GL_DEBUG=1 in the environment: enable_gl_debug_output(true), so that every GL error
// stops the program inside the call that made it, with the driver's message. Throws
// std::runtime_error when it is set and the context has no KHR_debug; does nothing when unset.
void enable_gl_debug_from_environment();

// What the callback has recorded in this process (all contexts): the number of error messages and
// the last one ("" if none). gl_debug_reset() sets both back.
int gl_debug_error_count();
std::string gl_debug_last_message();
void gl_debug_reset();

}  // namespace gd
