// Private: times the stages of an analysis and announces each one.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "hexcmap/report/mesh_info.h"

namespace hexcmap {

class Stage_clock {
 public:
  Stage_clock(std::vector<Stage_time>& times, const Stage_callback& cb) : times_(times), cb_(cb) {}
  /// Runs f() as stage `stage`; its time is recorded even if f throws.
  template <class F>
  auto run(const std::string& stage, F&& f) {
    if (cb_) cb_(stage);
    struct Record {
      std::vector<Stage_time>& times;
      const std::string& stage;
      std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
      ~Record() {
        times.push_back({stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
      }
    } record{times_, stage};
    return f();
  }

 private:
  std::vector<Stage_time>& times_;
  const Stage_callback& cb_;
};

}  // namespace hexcmap
