// Box2D 2.4's b2World::Step times each of its phases with b2Timer, for b2World::GetProfile,
// and there is no switch to turn that off. Edi never reads the profile; on the development
// VM the clock reads are a few per cent of an episode's time (about ten clock_gettime calls
// each physics step; docs/performance.md). These definitions stand in for libbox2d's own: a program's symbols
// come first in the dynamic linker's lookup, and libbox2d calls its timer through its PLT.
// The timer is then free, and GetProfile reads zeros (tests/engine/world_test.cpp checks
// that it does, so a Box2D built otherwise shows up). The file is compiled into each
// program that links edi_engine (CMake INTERFACE sources): an archive member that nothing
// references would not be linked in.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() = default;
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
