// Included before Dear ImGui's OpenGL 3 backend (IMGUI_IMPL_OPENGL_LOADER_CUSTOM):
// the GL entry points come straight from the GL provider the program links
// (OSMesa for mmsim-headless, libGL for the window), not from a GLX loader,
// which fails under OSMesa.
#pragma once
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
