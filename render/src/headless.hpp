#pragma once
// Headless rendering. Debian's VTK 9.1 is GLX-only (no OSMesa/EGL, checked at configure time:
// MHDEM_VTK_OFFSCREEN), and without an X server it aborts. So when no usable display exists,
// mhdem-render starts a private Xvfb: `Xvfb -displayfd` picks a free display number itself
// (atomically, by its lock files, so concurrent renderers never collide) and writes it to a pipe
// once it accepts connections. The server dies with the renderer: it is killed on every exit path
// (normal exit, errors, SIGINT/SIGTERM/SIGHUP/SIGQUIT, abort, crashes) and, if the renderer is
// killed with SIGKILL, by PR_SET_PDEATHSIG.

#include <string>

namespace mhdem::render {

// Makes sure VTK can open a render window: nothing with an OSMesa/EGL build or a working DISPLAY;
// otherwise starts a private Xvfb and sets DISPLAY. No Xvfb binary (searched as $MHDEM_XVFB, then
// Xvfb on PATH, then /usr/bin/Xvfb): RenderError saying to install the package xvfb.
void ensure_display();
// Stops the private Xvfb if one was started (also run at exit).
void stop_display();
// The display in use, for messages ("" when off-screen).
std::string display_name();

} // namespace mhdem::render
