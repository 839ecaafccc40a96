// Drops one file on an X window as a file manager does, through the XDND
// protocol (version 5, freedesktop.org XDND specification): enter with the
// type text/uri-list, one position over the window's middle, the target's
// status, the drop, the selection handed over as file://PATH, and the
// target's finished. The tests of the window use it to drop a scenario on
// mmsim (SDL_DROPFILE); xdotool has no drag and drop.
//   xdnd_drop WINDOW_ID FILE       (WINDOW_ID as xdotool prints it)
// Exit 0 once the target said finished, 1 on refusal or after 30 s.
#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <sys/select.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

constexpr long kXdndVersion = 5;
constexpr std::chrono::seconds kTimeout(30);

// file://PATH, every byte outside the URI's unreserved set and '/' as %XX.
std::string file_uri(const std::string& path) {
  std::string uri = "file://";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      uri += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      uri += hex;
    }
  }
  return uri;
}

struct Atoms {
  Atom aware, enter, position, status, drop, finished, selection, action_copy, uri_list;
  explicit Atoms(Display* d)
      : aware(XInternAtom(d, "XdndAware", False)),
        enter(XInternAtom(d, "XdndEnter", False)),
        position(XInternAtom(d, "XdndPosition", False)),
        status(XInternAtom(d, "XdndStatus", False)),
        drop(XInternAtom(d, "XdndDrop", False)),
        finished(XInternAtom(d, "XdndFinished", False)),
        selection(XInternAtom(d, "XdndSelection", False)),
        action_copy(XInternAtom(d, "XdndActionCopy", False)),
        uri_list(XInternAtom(d, "text/uri-list", False)) {}
};

void send_message(Display* d, Window target, Atom type, long l0, long l1, long l2, long l3, long l4) {
  XEvent e{};
  e.xclient.type = ClientMessage;
  e.xclient.display = d;
  e.xclient.window = target;
  e.xclient.message_type = type;
  e.xclient.format = 32;
  e.xclient.data.l[0] = l0;
  e.xclient.data.l[1] = l1;
  e.xclient.data.l[2] = l2;
  e.xclient.data.l[3] = l3;
  e.xclient.data.l[4] = l4;
  XSendEvent(d, target, False, NoEventMask, &e);
  XFlush(d);
}

// The next event, waiting up to the deadline; false on timeout.
bool next_event(Display* d, XEvent& e, std::chrono::steady_clock::time_point deadline) {
  while (XPending(d) == 0) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) return false;
    const auto us = std::chrono::duration_cast<std::chrono::microseconds>(left).count();
    timeval tv{static_cast<time_t>(us / 1000000), static_cast<suseconds_t>(us % 1000000)};
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(ConnectionNumber(d), &fds);
    select(ConnectionNumber(d) + 1, &fds, nullptr, nullptr, &tv);
  }
  XNextEvent(d, &e);
  return true;
}

int fail(const char* what) {
  std::fprintf(stderr, "xdnd_drop: %s\n", what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: xdnd_drop WINDOW_ID FILE");
  const Window target = std::strtoul(argv[1], nullptr, 0);
  const std::string data = file_uri(std::filesystem::absolute(argv[2]).string()) + "\r\n";
  Display* d = XOpenDisplay(nullptr);
  if (d == nullptr) return fail("cannot open the display");
  const Atoms a(d);

  // The target says it takes drops, and which protocol version.
  Atom type = None;
  int format = 0;
  unsigned long count = 0, after = 0;
  unsigned char* prop = nullptr;
  if (XGetWindowProperty(d, target, a.aware, 0, 1, False, AnyPropertyType, &type, &format, &count, &after, &prop) !=
          Success ||
      count == 0) {
    return fail("the window has no XdndAware property: it does not take drops");
  }
  const long version = std::min<long>(kXdndVersion, static_cast<long>(*reinterpret_cast<Atom*>(prop)));
  XFree(prop);

  const Window source = XCreateSimpleWindow(d, DefaultRootWindow(d), 0, 0, 1, 1, 0, 0, 0);
  XSetSelectionOwner(d, a.selection, source, CurrentTime);
  // The middle of the target, in root coordinates.
  XWindowAttributes attrs{};
  XGetWindowAttributes(d, target, &attrs);
  int x = 0, y = 0;
  Window child = None;
  XTranslateCoordinates(d, target, DefaultRootWindow(d), attrs.width / 2, attrs.height / 2, &x, &y, &child);

  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  send_message(d, target, a.enter, static_cast<long>(source), version << 24, static_cast<long>(a.uri_list), 0, 0);
  send_message(d, target, a.position, static_cast<long>(source), 0, (static_cast<long>(x) << 16) | y, CurrentTime,
               static_cast<long>(a.action_copy));
  bool dropped = false;
  XEvent e;
  while (next_event(d, e, deadline)) {
    if (e.type == ClientMessage && e.xclient.message_type == a.status && !dropped) {
      if ((e.xclient.data.l[1] & 1) == 0) return fail("the window refused the drop (XdndStatus)");
      send_message(d, target, a.drop, static_cast<long>(source), 0, CurrentTime, 0, 0);
      dropped = true;
    } else if (e.type == SelectionRequest) {
      // The target asks for the data: the URI list, in the property it named.
      const XSelectionRequestEvent& r = e.xselectionrequest;
      XEvent reply{};
      reply.xselection.type = SelectionNotify;
      reply.xselection.display = d;
      reply.xselection.requestor = r.requestor;
      reply.xselection.selection = r.selection;
      reply.xselection.target = r.target;
      reply.xselection.time = r.time;
      reply.xselection.property = None;
      if (r.target == a.uri_list && r.property != None) {
        XChangeProperty(d, r.requestor, r.property, a.uri_list, 8, PropModeReplace,
                        reinterpret_cast<const unsigned char*>(data.data()), static_cast<int>(data.size()));
        reply.xselection.property = r.property;
      }
      XSendEvent(d, r.requestor, False, NoEventMask, &reply);
      XFlush(d);
    } else if (e.type == ClientMessage && e.xclient.message_type == a.finished) {
      XCloseDisplay(d);
      return 0;
    }
  }
  return fail(dropped ? "no XdndFinished from the window" : "no XdndStatus from the window");
}
