// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Stopwatch.h
 * @brief Wall-clock seconds since construction or the last Restart (steady clock).
 */
#ifndef solt_Stopwatch_h
#define solt_Stopwatch_h

#include <chrono>

namespace solt
{
class Stopwatch
{
public:
  double Seconds() const
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  }
  void Restart() { this->Start = std::chrono::steady_clock::now(); }

private:
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};
} // namespace solt

#endif
