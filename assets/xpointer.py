"""Moves the X pointer of $DISPLAY to (X, Y) and, with `click`, clicks the left button there:
`python3 assets/xpointer.py X Y [click]`. For assets/pictures.sh, which needs to set the Rerun
viewer's time cursor and park the pointer where it shows no tooltip; it uses libX11 and the
XTEST extension (libXtst) through ctypes, so nothing beyond the X client libraries."""

import ctypes
import sys
import time

x11 = ctypes.CDLL("libX11.so.6")
xtst = ctypes.CDLL("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
display = x11.XOpenDisplay(None)
if not display:
    sys.exit("xpointer.py: cannot open the display (is DISPLAY set?)")
d = ctypes.c_void_p(display)
x, y = int(sys.argv[1]), int(sys.argv[2])
xtst.XTestFakeMotionEvent(d, -1, x, y, 0)
x11.XFlush(d)
if len(sys.argv) > 3 and sys.argv[3] == "click":
    time.sleep(0.2)
    xtst.XTestFakeButtonEvent(d, 1, True, 0)
    x11.XFlush(d)
    time.sleep(0.1)
    xtst.XTestFakeButtonEvent(d, 1, False, 0)
    x11.XFlush(d)
x11.XCloseDisplay(d)
