// SPDX-License-Identifier: MIT
#include "hal/params/ParamFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace hal::params {
namespace {
using mavlink_gen::services::ParamServer;
using mavlink_gen::services::SetResult;

std::vector<std::string> splitTabs(const std::string& line) {
    std::vector<std::string> fields;
    size_t start = 0;
    for (;;) {
        const size_t tab = line.find('\t', start);
        fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
        if (tab == std::string::npos) return fields;
        start = tab + 1;
    }
}

bool parseNumber(const std::string& s, double& out) {
    if (s.empty() || s.front() == ' ' || s.back() == ' ') return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && errno != ERANGE;
}

bool parseInt(const std::string& s, long lo, long hi, long& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    errno = 0;
    out = std::strtol(s.c_str(), &end, 10);
    return end == s.c_str() + s.size() && errno == 0 && out >= lo && out <= hi;
}

bool knownMavParamType(long t) { return t >= 1 && t <= 10; }  // UINT8 .. REAL64

struct Row {
    size_t line;
    size_t index;
    double value;
};

// Checks one data line; on success fills row and returns true, else appends an error.
bool parseRow(const std::string& line, size_t n, const ParamServer& server, Row& row, ParamLoadResult& r) {
    auto fail = [&](const std::string& msg) {
        r.errors.push_back({n, msg});
        return false;
    };
    const std::vector<std::string> f = splitTabs(line);
    if (f.size() != 5) return fail("expected 5 tab-separated fields, found " + std::to_string(f.size()));
    long sysid = 0, compid = 0, type = 0;
    if (!parseInt(f[0], 0, 255, sysid)) return fail("bad vehicle id '" + f[0] + "'");
    if (!parseInt(f[1], 0, 255, compid)) return fail("bad component id '" + f[1] + "'");
    if (compid != server.compid()) {
        ++r.other_components;
        return false;
    }
    if (!parseInt(f[4], 0, 255, type) || !knownMavParamType(type)) return fail("unknown type '" + f[4] + "'");
    const int index = server.find(f[2].c_str(), f[2].size() + 1);
    if (f[2].size() > ParamServer::kIdLen || index < 0) return fail("unknown parameter '" + f[2] + "'");
    const auto& d = server.desc(static_cast<size_t>(index));
    if (type != static_cast<long>(d.type)) {
        return fail("type mismatch for " + f[2] + ": file has " + f[4] + ", parameter is " +
                    std::to_string(static_cast<int>(d.type)));
    }
    double v = 0;
    if (!parseNumber(f[3], v)) return fail("bad value '" + f[3] + "' for " + f[2]);
    row = Row{n, static_cast<size_t>(index), v};
    return true;
}

std::string refusal(const ParamServer& server, const Row& row, const char* why) {
    return std::string(server.desc(row.index).name) + " refused: " + (why != nullptr ? why : "?");
}

std::string formatValue(const ParamServer& server, size_t i) {
    char buf[64];
    if (server.desc(i).type == mavlink_gen::services::ParamType::kReal32) {
        std::snprintf(buf, sizeof buf, "%.9g", server.value(i));
    } else {
        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(server.value(i)));
    }
    return buf;
}

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

bool writeAll(int fd, const std::string& text) {
    size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<size_t>(n);
    }
    return true;
}

std::string folderOf(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}
}  // namespace

std::string describe(const ParamFileError& e, const std::string& path) {
    return path + ":" + std::to_string(e.line) + ": " + e.message;
}

ParamLoadResult loadParams(std::istream& in, ParamServer& server) {
    ParamLoadResult r;
    r.opened = true;
    std::vector<Row> retry;
    std::string line;
    for (size_t n = 1; std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();  // saved on Windows
        if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
        Row row{};
        if (!parseRow(line, n, server, row, r)) continue;
        const char* why = nullptr;
        const SetResult s = server.setValue(row.index, row.value, &why);
        if (s == SetResult::kOk) ++r.applied;
        else if (s == SetResult::kRejected) retry.push_back(row);
        else r.errors.push_back({n, refusal(server, row, why)});
    }
    // Whole-struct refusals may depend on rows further down: retry while that makes progress.
    for (bool progress = true; progress && !retry.empty();) {
        progress = false;
        for (size_t i = 0; i < retry.size();) {
            if (server.setValue(retry[i].index, retry[i].value) == SetResult::kOk) {
                ++r.applied;
                retry.erase(retry.begin() + static_cast<std::ptrdiff_t>(i));
                progress = true;
            } else {
                ++i;
            }
        }
    }
    for (const Row& row : retry) {
        const char* why = nullptr;
        (void)server.setValue(row.index, row.value, &why);
        r.errors.push_back({row.line, refusal(server, row, why)});
    }
    std::sort(r.errors.begin(), r.errors.end(),
              [](const ParamFileError& a, const ParamFileError& b) { return a.line < b.line; });
    return r;
}

ParamLoadResult loadParamFile(const std::string& path, ParamServer& server) {
    std::ifstream in(path);
    if (!in) {
        ParamLoadResult r;
        r.errors.push_back({0, errnoText("cannot open")});
        return r;
    }
    ParamLoadResult r = loadParams(in, server);
    if (in.bad()) r.errors.push_back({0, errnoText("read failed")});
    server.markSaved(server.changeCount());
    return r;
}

std::string formatParams(const ParamServer& server, const ParamFileHeader& header) {
    std::string out = "# Onboard parameters for Vehicle " + std::to_string(server.sysid()) + "\n#\n";
    out += "# Stack: " + header.stack + "\n# Vehicle: " + header.vehicle + "\n";
    if (!header.version.empty()) out += "# Version: " + header.version + "\n";
    if (!header.git_revision.empty()) out += "# Git Revision: " + header.git_revision + "\n";
    out += "#\n# Vehicle-Id Component-Id Name Value Type\n";
    std::vector<size_t> order(server.count());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return std::strcmp(server.desc(a).name, server.desc(b).name) < 0; });
    for (size_t i : order) {
        out += std::to_string(server.sysid()) + "\t" + std::to_string(server.compid()) + "\t" + server.desc(i).name +
               "\t" + formatValue(server, i) + "\t" + std::to_string(static_cast<int>(server.desc(i).type)) + "\n";
    }
    return out;
}

bool saveParamFile(const std::string& path, const ParamServer& server, std::string* error,
                   const ParamFileHeader& header) {
    auto fail = [&](const std::string& what) {
        if (error != nullptr) *error = what;
        return false;
    };
    struct stat old {};
    const mode_t mode = ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644;
    std::string tmp = path + ".tmpXXXXXX";
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) return fail(errnoText(("cannot create a temporary file next to " + path).c_str()));
    const std::string text = formatParams(server, header);
    std::string why;
    if (!writeAll(fd, text)) why = errnoText("write failed");
    else if (::fchmod(fd, mode) != 0) why = errnoText("chmod failed");
    else if (::fsync(fd) != 0) why = errnoText("fsync failed");
    if (::close(fd) != 0 && why.empty()) why = errnoText("close failed");
    if (why.empty() && ::rename(tmp.c_str(), path.c_str()) != 0) why = errnoText("rename failed");
    if (!why.empty()) {
        ::unlink(tmp.c_str());
        return fail(why + " (" + path + " unchanged)");
    }
    // The rename is durable only once the folder's entry is on disk too.
    const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        (void)::fsync(dir);
        ::close(dir);
    }
    return true;
}

}  // namespace hal::params
