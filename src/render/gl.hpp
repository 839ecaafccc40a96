// The one place GL comes in: core-profile prototypes, no loader. Their
// addresses come from whatever the executable links (libOSMesa for
// mmsim-headless, libGL for the window), so mm_render links no GL itself.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
