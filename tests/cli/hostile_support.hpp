#pragma once
// Runs of the coopdyn executable as a user types them, and the README's
// promise for a refused run: the exit code, exactly one stderr line
// "coopdyn: error: ...", and no new or changed file in the directory.

#include <sys/stat.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace coopdyn::clitest {

namespace fs = std::filesystem;

inline fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(COOPDYN_CLI_WORKDIR) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

struct Run {
  int code = -1;
  std::string out, err;
};

/// `coopdyn <args>` in dir through sh (args are shell words), stdout and
/// stderr captured outside dir.
inline Run runIn(const fs::path& dir, const std::string& args) {
  const fs::path out = dir.parent_path() / (dir.filename().string() + ".stdout");
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string cmd = "cd '" + dir.string() + "' && '" COOPDYN_EXE "' " + args + " > '" + out.string() +
                          "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

/// Every entry of dir (recursively, links not followed) with its type, mode and content.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    struct stat st {};
    ::lstat(e.path().c_str(), &st);
    std::string v = std::to_string(st.st_mode) + ":";
    if (S_ISREG(st.st_mode)) v += slurp(e.path());
    if (S_ISLNK(st.st_mode)) v += fs::read_symlink(e.path()).string();
    s[fs::relative(e.path(), dir).string()] = v;
  }
  return s;
}

/// True if err is exactly one line "coopdyn: error: ...".
inline bool oneErrorLine(const std::string& err) {
  return err.rfind("coopdyn: error: ", 0) == 0 && err.find('\n') == err.size() - 1;
}

/// Runs args in dir and checks the promise of a refused run; returns stderr.
inline std::string refused(const fs::path& dir, const std::string& args, int code) {
  const auto before = snapshot(dir);
  const Run r = runIn(dir, args);
  INFO("coopdyn " << args << "\nstderr: " << r.err);
  CHECK(r.code == code);
  CHECK(oneErrorLine(r.err));
  CHECK(snapshot(dir) == before);
  return r.err;
}

}  // namespace coopdyn::clitest
