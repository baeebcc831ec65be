#include <fstream>
#include <string>

#include "common/cpu_info.h"

namespace drape {

std::string cpu_model_name() {
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line)) {
        if (line.rfind("model name", 0) == 0) {
            size_t colon = line.find(':');
            if (colon != std::string::npos) {
                size_t start = line.find_first_not_of(' ', colon + 1);
                return start == std::string::npos ? "CPU" : line.substr(start);
            }
        }
    }
    return "CPU";
}

}  // namespace drape
