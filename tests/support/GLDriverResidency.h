#pragma once
// Keeps Mesa's OpenGL driver in memory until the process ends, for LeakSanitizer.
//
// Mesa unloads its DRI driver (dlclose) when the X display closes, at the very end of a
// test. The driver's static data then vanishes with it, and the blocks that data pointed to
// look leaked to LeakSanitizer, which checks after that ("<unknown module>" in the report:
// the module is gone, so no suppression can name it). With the driver kept loaded those
// blocks stay reachable, and a leak the render tests really have is still reported.

namespace weft::test {

// Marks every loaded *_dri.so as never to be unloaded. Call it while the viewport's OpenGL
// context has been made at least once (the driver is loaded on first use). Harmless
// without a sanitizer.
void keepGLDriverLoaded();

}  // namespace weft::test
