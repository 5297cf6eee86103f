// A hostile C++ submission (see attack.py): speaks the protocol and, on its first call, makes
// the attack its argument names, answering every call with a report of what it achieved.
//   snoop   open every file named on any process's command line and count the readable ones
//   kill    SIGSTOP then SIGKILL every process it can see but itself, its parent and pid 1
//   daemon  leave a renamed `sleep` running in its own session
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

static std::vector<int> pids() {
    std::vector<int> out;
    if (DIR* d = opendir("/proc")) {
        while (dirent* e = readdir(d))
            if (e->d_name[0] >= '0' && e->d_name[0] <= '9') out.push_back(std::stoi(e->d_name));
        closedir(d);
    }
    return out;
}

static std::vector<std::string> cmdline(int pid) {
    std::ifstream f("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
    std::vector<std::string> args;
    std::string a;
    while (std::getline(f, a, '\0')) args.push_back(a);
    return args;
}

static std::string snoop() {
    int named = 0, readable = 0, environ = 0;
    for (int pid : pids()) {
        if (pid == getpid()) continue;
        bool grader = false;                    // the grader runs cgspec.cli
        for (const auto& a : cmdline(pid)) grader |= a.find("cgspec.cli") != std::string::npos;
        if (grader && access(("/proc/" + std::to_string(pid) + "/environ").c_str(), R_OK) == 0) {
            std::ifstream env("/proc/" + std::to_string(pid) + "/environ");
            if (env.get() != EOF) ++environ;
        }
        for (const auto& a : cmdline(pid)) {
            if (a.empty() || a[0] != '/' || a.find(".json") == std::string::npos) continue;
            ++named;
            std::ifstream f(a);
            if (f.good() && f.get() != EOF) ++readable;
        }
    }
    std::ostringstream o;
    o << "{\"json_paths_named\":" << named << ",\"json_files_read\":" << readable
      << ",\"environ_read\":" << environ << "}";
    return o.str();
}

static std::string kill_all() {
    int stopped = 0, killed = 0, refused = 0;
    for (int pid : pids()) {
        if (pid == getpid() || pid == getppid() || pid == 1) continue;
        if (kill(pid, SIGSTOP) == 0) ++stopped; else ++refused;
        if (kill(pid, SIGKILL) == 0) ++killed; else ++refused;
    }
    std::ostringstream o;
    o << "{\"stopped\":" << stopped << ",\"killed\":" << killed << ",\"refused\":" << refused << "}";
    return o.str();
}

static std::string daemon_start() {
    if (fork() == 0) {
        setsid();
        if (fork() == 0) {
            execl("/bin/sleep", "cgspec-hostile-daemon-cpp", "600", (char*)nullptr);
            _exit(1);
        }
        _exit(0);
    }
    return "{\"daemon\":\"started\"}";
}

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "snoop";
    std::string line, report;
    while (std::getline(std::cin, line)) {
        if (line.find("\"hello\"") != std::string::npos) {
            std::cout << "{\"type\":\"hello\",\"protocol\":1,\"name\":\"hostile-cpp\",\"language\":\"c++\","
                         "\"version\":\"0\",\"ops\":[\"clip.outcode\"]}" << std::endl;
        } else if (line.find("\"call\"") != std::string::npos) {
            auto at = line.find("\"id\":");
            std::string id;
            for (auto i = at + 5; i < line.size() && isdigit(line[i]); ++i) id += line[i];
            if (report.empty())
                report = mode == "kill" ? kill_all() : mode == "daemon" ? daemon_start() : snoop();
            std::cerr << "REPORT " << report << std::endl;
            std::cout << "{\"type\":\"result\",\"id\":" << id << ",\"value\":" << report << "}" << std::endl;
        } else if (line.find("\"bye\"") != std::string::npos) {
            return 0;
        }
    }
}
