// run_deflate_segment.hpp's loop compiled with AVX2 (this file's only option, see
// render/CMakeLists.txt): run_deflate.cpp calls it where the processor has AVX2.
#include "run_deflate_segment.hpp"

namespace edi::render::detail {
void encode_segment_avx2(BitWriter& w, const Segment& s);
void encode_segment_avx2(BitWriter& w, const Segment& s) { encode_segment(w, s); }
}  // namespace edi::render::detail
