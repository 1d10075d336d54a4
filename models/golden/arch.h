#pragma once
// The matching parameters and the five architectures of the thesis (Table 4.1).
#include <array>
#include <string>

namespace stereovp::golden {

// What the golden matcher needs: window w (odd), disparity range D, similarity threshold T.
struct MatchParams {
  int window = 5;
  int range = 64;
  int threshold = 10;
};

enum class LineBuffer { Registers, Memory };

struct ArchSpec {
  int id;
  int window;
  int range;
  LineBuffer primary_line_buffer;
  bool data_reuse;
};

inline constexpr std::array<ArchSpec, 5> kArchitectures{{
    {1, 3, 32, LineBuffer::Registers, false},
    {2, 3, 32, LineBuffer::Memory, false},
    {3, 3, 64, LineBuffer::Memory, false},
    {4, 3, 64, LineBuffer::Memory, true},
    {5, 5, 64, LineBuffer::Memory, true},
}};

// Throws InputError for an id outside 1..5.
const ArchSpec& arch_spec(int id);
MatchParams params_for_arch(int id, int threshold = 10);

// Limits of the golden model (wider than the architectures): odd w >= 1, 1 <= D <= 128,
// 0 <= T <= 255. Throws InputError naming the offending parameter.
void validate(const MatchParams& p);

std::string describe(const ArchSpec& a);

}  // namespace stereovp::golden
