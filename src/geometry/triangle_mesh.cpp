#include "modsynth/geometry/triangle_mesh.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcl/narrowphase/distance.h>

#include "fcl_mesh.hpp"

namespace modsynth::geometry {

namespace {

// What the reading child sends back: an error text, or the raw vertices and faces.
struct RawMesh {
  std::string error;
  std::vector<float> vertices;           // x, y, z per vertex, as assimp holds them
  std::vector<std::uint32_t> triangles;  // three indices per face, into `vertices`
};

// Runs in the child: assimp's view of the file, every mesh appended.
RawMesh readWithAssimp(const std::string& file, const MeshLimits& limits) {
  RawMesh out;
  Assimp::Importer importer;
  // ValidateDataStructure makes assimp itself refuse out-of-range indices and the like.
  // No vertex joining: it merges a NaN vertex into another instead of showing it.
  const aiScene* scene = importer.ReadFile(file, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    out.error = std::string("cannot read mesh: ") + importer.GetErrorString();
    return out;
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto first = static_cast<std::uint32_t>(out.vertices.size() / 3);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      out.vertices.insert(out.vertices.end(), {mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z});
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (int k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          out.error = "face " + std::to_string(f) + " names vertex " + std::to_string(face.mIndices[k]) + " of " +
                      std::to_string(mesh->mNumVertices);
          return out;
        }
        out.triangles.push_back(first + face.mIndices[k]);
      }
      if (out.triangles.size() / 3 > limits.max_triangles) {
        out.error = "more than " + std::to_string(limits.max_triangles) + " triangles";
        return out;
      }
    }
  }
  return out;
}

// The element counts a PLY or OFF header declares, held against the bytes the file has
// (each element takes at least a few bytes): a short file that claims 2e9 vertices is
// refused before any reader allocates for them. An empty answer: the counts fit.
std::string declaredCountsError(const std::string& file, std::uintmax_t bytes, const MeshLimits& limits) {
  std::ifstream in(file, std::ios::binary);
  std::string head(65536, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::istringstream lines(head);
  std::string line;
  std::getline(lines, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const double max_elements = 3.0 * static_cast<double>(limits.max_triangles);
  double need = 0.0, elements = 0.0;
  if (line == "ply") {
    bool binary = false;
    double per_element = 0.0, count = 0.0;
    auto closeElement = [&] { need += count * std::max(per_element, 1.0), elements += count; };
    auto sizeOf = [](const std::string& type) -> double {
      if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
      if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
      if (type == "double" || type == "float64") return 8;
      return 4;
    };
    while (std::getline(lines, line)) {
      std::istringstream words(line);
      std::string word;
      words >> word;
      if (word == "format") {
        words >> word;
        binary = word != "ascii";
      } else if (word == "element") {
        closeElement();
        std::string name;
        words >> name >> count;
        if (!words || !(count >= 0.0)) return "the PLY header declares an element count it cannot hold";
        per_element = 0.0;
      } else if (word == "property") {
        std::string type;
        words >> type;
        if (type == "list") words >> type;  // the count's type: a list holds at least its count
        per_element += binary ? sizeOf(type) : 2.0;  // ascii: a digit and a separator
      } else if (word == "end_header") {
        const std::streamoff header = lines.tellg();  // the elements follow the header
        if (header > 0) bytes -= std::min<std::uintmax_t>(bytes, static_cast<std::uintmax_t>(header));
        break;
      }
    }
    closeElement();
  } else if (line == "OFF") {
    double v = 0, f = 0;
    std::istringstream words(std::getline(lines, line) ? line : std::string());
    if (words >> v >> f) need = 6.0 * v + 2.0 * f, elements = v + f;  // "0 0 0\n" a vertex
  }
  if (elements > max_elements)
    return "the header declares " + std::to_string(static_cast<long long>(std::min(elements, 9e18))) +
           " elements, more than the limit of " + std::to_string(static_cast<long long>(max_elements));
  if (need > static_cast<double>(bytes))
    return "the header declares more elements than the file's " + std::to_string(bytes) + " bytes can hold";
  return "";
}

bool writeAll(int fd, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n <= 0) return false;
    p += n, bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

// The message: [error length][error][vertex floats][triangle indices], counts first.
void sendRawMesh(int fd, const RawMesh& m) {
  const std::uint64_t sizes[3] = {m.error.size(), m.vertices.size(), m.triangles.size()};
  writeAll(fd, sizes, sizeof sizes) && writeAll(fd, m.error.data(), m.error.size()) &&
      (m.vertices.empty() || writeAll(fd, m.vertices.data(), m.vertices.size() * sizeof(float))) &&
      (m.triangles.empty() || writeAll(fd, m.triangles.data(), m.triangles.size() * sizeof(std::uint32_t)));
}

// Reads the child's whole message, or gives up at `deadline` or when `stop` is set.
bool readAll(int fd, std::string& bytes, std::chrono::steady_clock::time_point deadline,
             const std::atomic<bool>* stop) {
  char buf[65536];
  for (;;) {
    if (stop != nullptr && stop->load()) return false;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    // A signal interrupts poll (EINTR): the loop looks at `stop` again at once.
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 100)));
    if (ready < 0 && errno != EINTR) return false;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;  // the child closed its end
    bytes.append(buf, static_cast<std::size_t>(n));
  }
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif

RawMesh readInChild(const std::string& file, std::uintmax_t file_bytes, const MeshLimits& limits) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw MeshError(file + ": cannot read mesh: no pipe: " + std::strerror(errno));
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]), ::close(fds[1]);
    throw MeshError(file + ": cannot read mesh: cannot start the reader: " + std::strerror(errno));
  }
  if (pid == 0) {  // the child: read, send, and leave without running any exit handler
    ::close(fds[0]);
    // Dies with its parent (and at once if the parent is already gone), and cannot take
    // more than its share of memory whatever the file claims.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);
    if (!kAddressSanitizer) {
      // On top of what the child already maps (the parent's heap and thread stacks).
      std::size_t mapped_pages = 0;
      if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(statm, "%zu", &mapped_pages) != 1) mapped_pages = 0;
        std::fclose(statm);
      }
      const rlim_t bytes = static_cast<rlim_t>(mapped_pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) +
                                               limits.memory_base + limits.memory_per_byte * file_bytes);
      const rlimit limit{bytes, bytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    try {
      sendRawMesh(fds[1], readWithAssimp(file, limits));
    } catch (const std::bad_alloc&) {
      RawMesh m;
      m.error = "cannot read mesh: the reader ran out of its memory limit";
      sendRawMesh(fds[1], m);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string bytes;
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(limits.max_read_seconds));
  const bool finished = readAll(fds[0], bytes, deadline, limits.stop);
  ::close(fds[0]);
  if (!finished) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished && limits.stop != nullptr && limits.stop->load())
    throw MeshReadStopped(file + ": the mesh read was stopped by a signal");
  if (!finished)
    throw MeshError(file + ": cannot read mesh: the reader did not finish within " +
                    std::to_string(static_cast<int>(limits.max_read_seconds)) + " s");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw MeshError(file + ": cannot read mesh: the reader crashed on it");
  RawMesh out;
  std::uint64_t sizes[3];
  if (bytes.size() < sizeof sizes) throw MeshError(file + ": cannot read mesh: the reader sent nothing");
  std::memcpy(sizes, bytes.data(), sizeof sizes);
  const std::size_t need = sizeof sizes + sizes[0] + sizes[1] * sizeof(float) + sizes[2] * sizeof(std::uint32_t);
  if (bytes.size() != need) throw MeshError(file + ": cannot read mesh: the reader sent a short answer");
  const char* p = bytes.data() + sizeof sizes;
  out.error.assign(p, sizes[0]);
  p += sizes[0];
  out.vertices.resize(sizes[1]);
  out.triangles.resize(sizes[2]);
  if (!out.vertices.empty()) std::memcpy(out.vertices.data(), p, sizes[1] * sizeof(float));
  p += sizes[1] * sizeof(float);
  if (!out.triangles.empty()) std::memcpy(out.triangles.data(), p, sizes[2] * sizeof(std::uint32_t));
  return out;
}

}  // namespace

TriangleMesh loadTriangleMesh(const std::string& file, double scale, const MeshLimits& limits) {
  MeshPlacement placement;
  placement.scale = Eigen::Vector3d::Constant(scale);
  return loadTriangleMesh(file, placement, limits);
}

TriangleMesh cylinderPrism(double radius, double length, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& translation, int sides) {
  TriangleMesh out;
  const double corner = radius / std::cos(M_PI / sides);  // the faces' midlines touch the cylinder
  for (const double z : {-0.5 * length, 0.5 * length}) {
    for (int k = 0; k < sides; ++k) {
      const double a = 2.0 * M_PI * k / sides;
      out.vertices.push_back(rotation * Eigen::Vector3d(corner * std::cos(a), corner * std::sin(a), z) + translation);
    }
  }
  out.vertices.push_back(rotation * Eigen::Vector3d(0, 0, -0.5 * length) + translation);
  out.vertices.push_back(rotation * Eigen::Vector3d(0, 0, 0.5 * length) + translation);
  const int bottom = 2 * sides, top = 2 * sides + 1;
  for (int k = 0; k < sides; ++k) {
    const int n = (k + 1) % sides;
    out.triangles.push_back({k, n, sides + n});  // outward normals, counter-clockwise seen from outside
    out.triangles.push_back({k, sides + n, sides + k});
    out.triangles.push_back({bottom, n, k});
    out.triangles.push_back({top, sides + k, sides + n});
  }
  out.lo = out.hi = out.vertices.front();
  for (const auto& v : out.vertices) out.lo = out.lo.cwiseMin(v), out.hi = out.hi.cwiseMax(v);
  return out;
}

TriangleMesh loadTriangleMesh(const std::string& file, const MeshPlacement& placement, const MeshLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshError(file + ": not a regular file");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) throw MeshError(file + ": cannot read mesh: " + ec.message());
  if (bytes > limits.max_file_bytes)
    throw MeshError(file + ": mesh file of " + std::to_string(bytes) + " bytes, more than the limit of " +
                    std::to_string(limits.max_file_bytes));
  if (const std::string why = declaredCountsError(file, bytes, limits); !why.empty())
    throw MeshError(file + ": cannot read mesh: " + why);
  const RawMesh raw = readInChild(file, bytes, limits);
  if (!raw.error.empty()) throw MeshError(file + ": " + raw.error);
  TriangleMesh out;
  out.lo = Eigen::Vector3d::Constant(INFINITY);
  out.hi = Eigen::Vector3d::Constant(-INFINITY);
  const std::size_t vertices = raw.vertices.size() / 3;
  for (std::size_t v = 0; v < vertices; ++v) {
    const Eigen::Vector3d p =
        placement.rotation *
            placement.scale.cwiseProduct(Eigen::Vector3d(raw.vertices[3 * v], raw.vertices[3 * v + 1], raw.vertices[3 * v + 2])) +
        placement.translation;
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > limits.max_coordinate)
      throw MeshError(file + ": vertex " + std::to_string(v) + " is not finite or beyond " +
                      std::to_string(static_cast<long long>(limits.max_coordinate)) + " m after scaling");
    out.vertices.push_back(p);
    out.lo = out.lo.cwiseMin(p), out.hi = out.hi.cwiseMax(p);
  }
  for (std::size_t t = 0; t + 2 < raw.triangles.size(); t += 3) {
    std::array<int, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      if (raw.triangles[t + k] >= vertices) throw MeshError(file + ": a face names a vertex the file does not have");
      tri[k] = static_cast<int>(raw.triangles[t + k]);
    }
    out.triangles.push_back(tri);
  }
  if (out.triangles.empty()) throw MeshError(file + ": mesh has no triangles");
  return out;
}

MeshGeometry::MeshGeometry(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = std::move(mesh);
  impl_->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(impl_->mesh.vertices.begin(), impl_->mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(impl_->mesh.triangles.size());
  for (const auto& t : impl_->mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  impl_->bvh->beginModel();
  impl_->bvh->addSubModel(points, tris);
  impl_->bvh->endModel();
  impl_->object = std::make_unique<fcl::CollisionObjectd>(impl_->bvh);
}

MeshGeometry::~MeshGeometry() = default;

const TriangleMesh& MeshGeometry::mesh() const { return impl_->mesh; }

double MeshGeometry::pointDistance(const Eigen::Vector3d& p) const {
  // A point is a sphere of (almost) zero radius; a new one per query, since making a
  // CollisionObject writes into its geometry.
  fcl::Transform3d T = fcl::Transform3d::Identity();
  T.translation() = p;
  const fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9), T);
  fcl::DistanceRequestd req;
  fcl::DistanceResultd res;
  fcl::distance(&point, impl_->object.get(), req, res);
  return std::max(0.0, res.min_distance);
}

}  // namespace modsynth::geometry
