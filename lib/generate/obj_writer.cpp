#include "generate/obj_writer.h"

#include "io/atomic_file.h"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace plenoscene {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// Appends to `text` and flushes it to `file` in chunks of about 4 MB.
class ChunkedWriter {
 public:
  ChunkedWriter(std::FILE* file, const std::string& path) : file_(file), path_(path) {}
  fmt::memory_buffer& text() { return text_; }
  void flushIfFull() {
    if (text_.size() > (std::size_t{4} << 20)) flush();
  }
  void flush() {
    if (std::fwrite(text_.data(), 1, text_.size(), file_) != text_.size())
      throw writeFailure(path_);
    text_.clear();
  }

 private:
  std::FILE* file_;
  const std::string& path_;
  fmt::memory_buffer text_;
};

}  // namespace

void writeObj(const std::string& path, const TriangleMesh& mesh, const std::string& comment) {
  AtomicFile file(path);
  std::unique_ptr<std::FILE, FileCloser> out(std::fopen(file.temporaryPath().c_str(), "wb"));
  if (!out) throw std::runtime_error("cannot create " + file.temporaryPath());
  ChunkedWriter writer(out.get(), file.temporaryPath());
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) fmt::format_to(std::back_inserter(writer.text()), "# {}\n", line);
  fmt::format_to(std::back_inserter(writer.text()), "# {} vertices, {} triangles\n", mesh.vertices.size(),
                 mesh.triangleCount());
  for (const Vec3d& v : mesh.vertices) {
    fmt::format_to(std::back_inserter(writer.text()), "v {:.4f} {:.4f} {:.4f}\n", v.x, v.y, v.z);
    writer.flushIfFull();
  }
  for (const auto& t : mesh.triangles) {
    fmt::format_to(std::back_inserter(writer.text()), "f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
    writer.flushIfFull();
  }
  writer.flush();
  if (std::fclose(out.release()) != 0) throw writeFailure(file.temporaryPath());
  file.commit();
}

}  // namespace plenoscene
