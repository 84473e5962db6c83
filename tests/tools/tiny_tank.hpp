#pragma once
// Test helper: the tiny 2D tank the tool tests run (0.2 m x 0.1 m of water at h = 0.02 m, no
// damping phase, 5 frames), and the same with a water-level gauge.
#include <string>

namespace sph::test {

inline const std::string kTinyTankWater = R"([case]
name = "tiny"
dim = 2
[resolution]
h = 0.02
[time]
end = 0.02
[output]
interval = 0.005
[damping]
enabled = false
[domain]
min = [-0.1, -0.1]
max = [0.3, 0.3]
[[wall]]
point = [0, 0]
normal = [0, 1]
[[wall]]
point = [0, 0]
normal = [1, 0]
[[wall]]
point = [0.2, 0]
normal = [-1, 0]
[[fluid]]
min = [0, 0]
max = [0.2, 0.1]
)";
// ... with a water-level gauge (RUN/monitors/gauge.csv)
inline const std::string kTinyTank = kTinyTankWater + R"([[monitor]]
name = "gauge"
type = "gauge"
point = [0.1, 0]
)";

}  // namespace sph::test
