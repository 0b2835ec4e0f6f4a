#pragma once

#include <string>
#include <vector>

namespace phri::arm {
// One subplot per joint, the series against its [lo, hi] band (dashed red), written as PNG.
void plotJointSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                     const std::vector<std::vector<double>>& series, const std::vector<double>& lo,
                     const std::vector<double>& hi);
// The same with a label per subplot.
void plotSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                const std::vector<double>& lo, const std::vector<double>& hi);
}
