// SPDX-License-Identifier: MIT
#pragma once
// Files for the simulator's tests: a whole file as a string, and a fresh folder under /tmp that
// is removed with everything in it when the test is done.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace sim::scenario::test {

inline std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

class TempFolder {
public:
    explicit TempFolder(const char* name) {
        std::string tmpl = std::string("/tmp/") + name + "-XXXXXX";
        if (mkdtemp(tmpl.data()) != nullptr) m_path = tmpl;
    }
    ~TempFolder() {
        if (!m_path.empty()) (void)std::system(("rm -rf '" + m_path + "'").c_str());
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const std::string& path() const { return m_path; }  // empty when it could not be made

private:
    std::string m_path;
};

}  // namespace sim::scenario::test
