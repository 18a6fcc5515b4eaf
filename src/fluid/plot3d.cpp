#include "fluid/plot3d.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/error.hpp"

namespace fsi::fluid {

namespace {
// Whitespace-separated tokens with a line counter for messages.
class Tokens {
 public:
  explicit Tokens(const std::filesystem::path& file) : file_(file), in_(file) {
    if (!in_) throw InputError(fmt::format("{}: cannot open Plot3D file", file.string()));
  }
  // Next token or empty at end of file.
  std::string next() {
    std::string t;
    char ch;
    while (in_.get(ch)) {
      if (ch == '\n') ++line_;
      if (std::isspace(static_cast<unsigned char>(ch))) {
        if (!t.empty()) return t;
        continue;
      }
      // Plot3D writers sometimes separate by commas.
      if (ch == ',') {
        if (!t.empty()) return t;
        continue;
      }
      t.push_back(ch);
    }
    return t;
  }
  long integer(const std::string& what) {
    const std::string t = next();
    if (t.empty()) throw InputError(fmt::format("{}: file ends before {}", file_.string(), what));
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (*end != '\0' || errno != 0)
      throw InputError(
          fmt::format("{}:{}: {} is '{}', expected an integer", file_.string(), line_ + 1, what, t));
    return v;
  }
  const std::filesystem::path& file() const { return file_; }
  long line() const { return line_ + 1; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  long line_ = 0;
};

// ---- Fortran-unformatted binary ----
bool host_little() {
  const std::uint16_t one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}
template <typename T>
T from_bytes(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  for (std::size_t q = 0; q < sizeof(T); ++q) b[q] = p[swap ? sizeof(T) - 1 - q : q];
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}
template <typename T>
void append_bytes(std::string& out, T v, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

class BinaryReader {
 public:
  BinaryReader(const std::filesystem::path& file, std::uintmax_t size, bool swap)
      : file_(file), in_(file, std::ios::binary), size_(size), swap_(swap) {
    if (!in_) throw InputError(fmt::format("{}: cannot open Plot3D file", file.string()));
  }
  std::uintmax_t left() const { return size_ - pos_; }
  // Reads a record marker; `what` names the record for messages.
  std::uint32_t marker(const std::string& what) {
    unsigned char b[4];
    read(b, 4, what);
    return from_bytes<std::uint32_t>(b, swap_);
  }
  void read(unsigned char* p, std::size_t n, const std::string& what) {
    if (n > left() || !in_.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n)))
      throw InputError(
          fmt::format("{}: truncated binary Plot3D file: ends inside {} (offset {}, {} bytes left)",
                      file_.string(), what, pos_, left()));
    pos_ += n;
  }
  // Opens a record of `expected` bytes (checking the leading marker and the file size).
  void open(std::uint64_t expected, const std::string& what) {
    const std::uint32_t m = marker(what);
    if (m != expected)
      throw InputError(fmt::format("{}: {} record marker is {} bytes, expected {} (offset {})",
                                   file_.string(), what, m, expected, pos_ - 4));
    if (expected + 4 > left())
      throw InputError(fmt::format("{}: {} claims {} bytes but the file has only {} left: truncated",
                                   file_.string(), what, expected, left()));
  }
  void close(std::uint64_t expected, const std::string& what) {
    const std::uint32_t m = marker(what);
    if (m != expected)
      throw InputError(fmt::format("{}: trailing record marker of {} is {}, expected {}", file_.string(),
                                   what, m, expected));
  }
  bool swap() const { return swap_; }
  std::uintmax_t offset() const { return pos_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::uintmax_t size_;
  std::uintmax_t pos_ = 0;
  bool swap_;
};

std::vector<Plot3dBlock> read_binary(const std::filesystem::path& file, std::uintmax_t size, ByteOrder order,
                                     Plot3dFileInfo* info) {
  const bool swap = (order == ByteOrder::little) != host_little();
  BinaryReader r(file, size, swap);
  r.open(4, "the block-count record");
  unsigned char b4[4];
  r.read(b4, 4, "the block count");
  const auto nb = from_bytes<std::int32_t>(b4, swap);
  r.close(4, "the block-count record");
  if (nb < 1 || static_cast<std::uintmax_t>(nb) * 12 + 8 > r.left())
    throw InputError(fmt::format("{}: binary Plot3D block count {} must be >= 1 and fit the file's {} bytes",
                                 file.string(), nb, size));
  const auto nbs = static_cast<std::size_t>(nb);
  std::vector<Plot3dBlock> blocks(nbs);
  r.open(12ULL * nbs, "the node-count record");
  std::vector<unsigned char> dims(12 * nbs);
  r.read(dims.data(), dims.size(), "the node counts");
  r.close(12ULL * nbs, "the node-count record");
  std::uint64_t nodes = 0;
  double claimed = 0.0;
  for (std::size_t q = 0; q < nbs; ++q) {
    int* d[3] = {&blocks[q].ni, &blocks[q].nj, &blocks[q].nk};
    for (std::size_t c = 0; c < 3; ++c) {
      const auto v = from_bytes<std::int32_t>(dims.data() + 12 * q + 4 * c, swap);
      const char* names[3] = {"ni", "nj", "nk"};
      if (v < 1)
        throw InputError(fmt::format("{}: block {} of {}: {} = {} must be a node count >= 1", file.string(),
                                     q + 1, nb, names[c], v));
      *d[c] = v;
    }
    claimed += static_cast<double>(blocks[q].ni) * static_cast<double>(blocks[q].nj) *
               static_cast<double>(blocks[q].nk);
  }
  // In floating point first (a product of three int32 counts overflows 64 bits): even
  // in real*4 the coordinates need 12 bytes per node.
  if (12.0 * claimed > static_cast<double>(r.left()))
    throw InputError(
        fmt::format("{}: header claims {:.0f} nodes in {} blocks but only {} bytes follow the header "
                    "(12 per node at least): truncated or not a Plot3D grid",
                    file.string(), claimed, nb, r.left()));
  for (const auto& B : blocks)
    nodes += static_cast<std::uint64_t>(B.ni) * static_cast<std::uint64_t>(B.nj) *
             static_cast<std::uint64_t>(B.nk);
  // Precision from the first block's record marker; then the whole file must match.
  const auto n0 = static_cast<std::uint64_t>(blocks[0].ni) * static_cast<std::uint64_t>(blocks[0].nj) *
                  static_cast<std::uint64_t>(blocks[0].nk);
  std::uint32_t first = 0;
  {
    std::ifstream peek(file, std::ios::binary);
    peek.seekg(static_cast<std::streamoff>(r.offset()));
    unsigned char m[4] = {0, 0, 0, 0};
    if (!peek.read(reinterpret_cast<char*>(m), 4))
      throw InputError(
          fmt::format("{}: truncated binary Plot3D file: no coordinates after the header ({} bytes)",
                      file.string(), size));
    first = from_bytes<std::uint32_t>(m, swap);
  }
  const std::size_t width = first == 12 * n0 ? 4 : 8;
  if (first != 12 * n0 && first != 24 * n0)
    throw InputError(
        fmt::format("{}: block 1 record is {} bytes; {} x {} x {} nodes need {} (real*4) or {} "
                    "(real*8)",
                    file.string(), first, blocks[0].ni, blocks[0].nj, blocks[0].nk, 12 * n0, 24 * n0));
  const std::uint64_t need = 3 * width * nodes + 8 * nbs;
  if (need != r.left())
    throw InputError(
        fmt::format("{}: header claims {} nodes in {} blocks ({} bytes of real*{} records) but {} "
                    "bytes follow the header",
                    file.string(), nodes, nb, need, width, r.left()));
  std::vector<unsigned char> buf;
  for (std::size_t q = 0; q < nbs; ++q) {
    auto& B = blocks[q];
    const std::size_t n =
        static_cast<std::size_t>(B.ni) * static_cast<std::size_t>(B.nj) * static_cast<std::size_t>(B.nk);
    const std::string what = fmt::format("block {} of {}", q + 1, nb);
    r.open(3 * width * n, what);
    buf.resize(3 * width * n);
    r.read(buf.data(), buf.size(), what);
    r.close(3 * width * n, what);
    B.xyz.assign(n, Vec3::Zero());
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t m = 0; m < n; ++m) {
        const unsigned char* p = buf.data() + width * (c * n + m);
        const double v = width == 4 ? from_bytes<float>(p, swap) : from_bytes<double>(p, swap);
        if (!std::isfinite(v))
          throw InputError(
              fmt::format("{}: block {} {} coordinate {} is not finite", file.string(), q + 1, "xyz"[c], m));
        B.xyz[m][static_cast<Eigen::Index>(c)] = v;
      }
  }
  if (info) *info = Plot3dFileInfo{Plot3dEncoding::binary, order, width == 4};
  return blocks;
}

void write_binary(const std::filesystem::path& file, const std::vector<Plot3dBlock>& blocks,
                  const Plot3dWriteOptions& o) {
  const bool swap = (o.byte_order == ByteOrder::little) != host_little();
  const std::size_t width = o.single_precision ? 4 : 8;
  std::string out;
  const auto mark = [&](std::uint64_t n) {
    if (n > 0xffffffffULL)
      throw InputError(
          fmt::format("{}: a record of {} bytes does not fit a 4-byte record marker", file.string(), n));
    append_bytes<std::uint32_t>(out, static_cast<std::uint32_t>(n), swap);
  };
  mark(4);
  append_bytes<std::int32_t>(out, static_cast<std::int32_t>(blocks.size()), swap);
  mark(4);
  mark(12 * blocks.size());
  for (const auto& B : blocks)
    for (int d : {B.ni, B.nj, B.nk}) append_bytes<std::int32_t>(out, d, swap);
  mark(12 * blocks.size());
  for (const auto& B : blocks) {
    const std::uint64_t len = 3 * width * B.xyz.size();
    mark(len);
    for (int c = 0; c < 3; ++c)
      for (const auto& x : B.xyz) {
        if (width == 4)
          append_bytes<float>(out, static_cast<float>(x[c]), swap);
        else
          append_bytes<double>(out, x[c], swap);
      }
    mark(len);
  }
  std::ofstream f(file, std::ios::binary);
  if (!f) throw InputError(fmt::format("{}: cannot write Plot3D file", file.string()));
  f.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!f) throw InputError(fmt::format("{}: write failed", file.string()));
}
}  // namespace

std::vector<Plot3dBlock> read_plot3d(const std::filesystem::path& file, Plot3dFileInfo* info) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(fmt::format("{}: cannot open Plot3D file ({})", file.string(), ec.message()));
  {
    std::ifstream probe(file, std::ios::binary);
    unsigned char head[4] = {0, 0, 0, 0};
    if (!probe.read(reinterpret_cast<char*>(head), 4)) probe.clear();
    const auto le = static_cast<std::uint32_t>(head[0] | head[1] << 8 | head[2] << 16 | head[3] << 24);
    const auto be = static_cast<std::uint32_t>(head[3] | head[2] << 8 | head[1] << 16 | head[0] << 24);
    if (le == 4 || be == 4)
      return read_binary(file, bytes, le == 4 ? ByteOrder::little : ByteOrder::big, info);
  }
  if (info) *info = Plot3dFileInfo{};
  Tokens tok(file);
  const long nb = tok.integer("the number of blocks");
  if (nb < 1 || nb > 1000000 || static_cast<double>(nb) * 2.0 > static_cast<double>(bytes))
    throw InputError(fmt::format(
        "{}: number of blocks {} must be in [1, 1e6] and fit the file's {} bytes (multi-block whole-grid 3D "
        "format)",
        file.string(), nb, bytes));
  std::vector<Plot3dBlock> blocks(static_cast<std::size_t>(nb));
  for (long b = 0; b < nb; ++b) {
    auto& B = blocks[static_cast<std::size_t>(b)];
    const char* names[3] = {"ni", "nj", "nk"};
    int* dims[3] = {&B.ni, &B.nj, &B.nk};
    for (int d = 0; d < 3; ++d) {
      const long n = tok.integer(fmt::format("{} of block {} of {}", names[d], b + 1, nb));
      if (n < 1 || n > 100000000)
        throw InputError(fmt::format("{}: block {} of {}: {} = {} must be a node count >= 1", file.string(),
                                     b + 1, nb, names[d], n));
      *dims[d] = static_cast<int>(n);
    }
  }
  // Every coordinate takes at least one byte: a header claiming more is refused
  // before anything is allocated (a loose bound, so that malformed values further
  // on are still reported as such).
  double claimed = 0.0;
  for (const auto& B : blocks) claimed += 3.0 * B.ni * static_cast<double>(B.nj) * B.nk;
  if (claimed > static_cast<double>(bytes))
    throw InputError(
        fmt::format("{}: header claims {:.0f} coordinates but the file has only {} bytes "
                    "(an ASCII coordinate needs at least 1): truncated or not a Plot3D grid",
                    file.string(), claimed, bytes));
  for (long b = 0; b < nb; ++b) {
    auto& B = blocks[static_cast<std::size_t>(b)];
    const std::size_t n =
        static_cast<std::size_t>(B.ni) * static_cast<std::size_t>(B.nj) * static_cast<std::size_t>(B.nk);
    B.xyz.assign(n, Vec3::Zero());
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < n; ++q) {
        const std::string t = tok.next();
        if (t.empty())
          throw InputError(
              fmt::format("{}: truncated: block {} of {} ({} x {} x {} nodes): file ends after {} of {} "
                          "{} coordinates",
                          file.string(), b + 1, nb, B.ni, B.nj, B.nk, q, n, "xyz"[c]));
        char* end = nullptr;
        double v = std::strtod(t.c_str(), &end);
        if (*end == 'D' || *end == 'd') {
          std::string u = t;
          u[static_cast<std::size_t>(end - t.c_str())] = 'e';
          v = std::strtod(u.c_str(), &end);
        }
        if (*end != '\0' || !std::isfinite(v))
          throw InputError(fmt::format("{}:{}: block {} {} coordinate {} is '{}', expected a finite number",
                                       file.string(), tok.line(), b + 1, "xyz"[c], q, t));
        B.xyz[q][c] = v;
      }
  }
  const std::string extra = tok.next();
  if (!extra.empty())
    throw InputError(fmt::format("{}:{}: unexpected data '{}' after the last block (header says {} blocks)",
                                 file.string(), tok.line(), extra, nb));
  return blocks;
}

void write_plot3d(const std::filesystem::path& file, const std::vector<Plot3dBlock>& blocks,
                  const Plot3dWriteOptions& options) {
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto& B = blocks[b];
    if (B.xyz.size() !=
        static_cast<std::size_t>(B.ni) * static_cast<std::size_t>(B.nj) * static_cast<std::size_t>(B.nk))
      throw InputError(fmt::format("write_plot3d {}: block {} has {} nodes for {} x {} x {}", file.string(),
                                   b, B.xyz.size(), B.ni, B.nj, B.nk));
  }
  if (options.encoding == Plot3dEncoding::binary) {
    write_binary(file, blocks, options);
    return;
  }
  std::ofstream out(file);
  if (!out) throw InputError(fmt::format("{}: cannot write Plot3D file", file.string()));
  fmt::memory_buffer buf;
  fmt::format_to(std::back_inserter(buf), "{}\n", blocks.size());
  for (const auto& B : blocks) fmt::format_to(std::back_inserter(buf), "{} {} {}\n", B.ni, B.nj, B.nk);
  for (const auto& B : blocks)
    for (int c = 0; c < 3; ++c) {
      std::size_t col = 0;
      for (const auto& x : B.xyz) {
        fmt::format_to(std::back_inserter(buf), "{:.17g}", x[c]);
        buf.push_back(++col % 4 == 0 ? '\n' : ' ');
      }
      if (col % 4 != 0) buf.push_back('\n');
    }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  if (!out) throw InputError(fmt::format("{}: write failed", file.string()));
}

std::string plot3d_case_grid_section(const MultiblockGrid& grid, const std::string& file_name) {
  fmt::memory_buffer out;
  const auto put = [&](const std::string& text) { out.append(text.data(), text.data() + text.size()); };
  put(fmt::format("[grid]\ngenerator = \"plot3d\"\nfile = \"{}\"\n", file_name));
  const auto range = [](const PatchRange& r) {
    return fmt::format("[{}, {}, {}, {}]", r.lo[0], r.hi[0], r.lo[1], r.hi[1]);
  };
  const auto& patches = grid.patches();
  for (const auto& p : patches) {
    if (p.connection >= 0) continue;
    put(fmt::format("\n[[grid.patch]]\nblock = {}\nface = \"{}\"\nrange = {}\ntype = \"{}\"\nname = \"{}\"\n",
                    p.block, face_name(p.face), range(p.range), p.type, p.name));
  }
  for (const auto& c : grid.connections()) {
    const auto& a = patches[static_cast<std::size_t>(c.patch_a)];
    const auto& b = patches[static_cast<std::size_t>(c.patch_b)];
    put(
        fmt::format("\n[[grid.interface]]\nname = \"{}\"\ntype = \"{}\"\nblock_a = {}\nface_a = \"{}\"\n"
                    "range_a = {}\nblock_b = {}\nface_b = \"{}\"\nrange_b = {}\n",
                    a.name, c.periodic ? "periodic" : "interface", a.block, face_name(a.face), range(a.range),
                    b.block, face_name(b.face), range(b.range)));
    if (c.periodic && c.transform.rotates()) {
      const Eigen::AngleAxisd aa(c.transform.rotation);
      const Vec3& o = c.transform.origin;
      put(fmt::format("rotation_angle = {}\nrotation_axis = [{}, {}, {}]\nrotation_origin = [{}, {}, {}]\n",
                      aa.angle() * 180.0 / 3.14159265358979323846, aa.axis().x(), aa.axis().y(),
                      aa.axis().z(), o.x(), o.y(), o.z()));
    } else if (c.periodic) {
      const Vec3& t = c.transform.translation;
      put(fmt::format("translation = [{}, {}, {}]\n", t.x(), t.y(), t.z()));
    }
  }
  return fmt::to_string(out);
}

std::vector<Plot3dBlock> plot3d_blocks(const MultiblockGrid& grid) {
  std::vector<Plot3dBlock> out;
  for (const auto& b : grid.blocks())
    out.push_back(Plot3dBlock{b.ni() + 1, b.nj() + 1, b.nk() + 1, b.real_nodes()});
  return out;
}

std::vector<StructuredBlock> structured_blocks(const std::vector<Plot3dBlock>& blocks,
                                               const std::string& name_prefix) {
  std::vector<StructuredBlock> out;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto& B = blocks[b];
    if (B.ni < 2 || B.nj < 2 || B.nk < 2)
      throw InputError(
          fmt::format("Plot3D block {} has {} x {} x {} nodes: a 3D block needs at least 2 per direction",
                      b + 1, B.ni, B.nj, B.nk));
    out.emplace_back(fmt::format("{}{}", name_prefix, b), B.ni - 1, B.nj - 1, B.nk - 1, B.xyz);
  }
  return out;
}

}  // namespace fsi::fluid
