#include "output_files.h"

#include <nlohmann/json.hpp>
#include <stb/stb_image_write.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "embree_scene.h"
#include "global_lines.h"
#include "setting_words.h"

namespace radiosity {

std::string csvText(const Solution& solution, const Scene& scene) {
  std::string text = "patch,material,area,cx,cy,cz,B_r,B_g,B_b\n";
  char row[512];
  for (size_t i = 0; i < solution.patches.size(); ++i) {
    const Patch& p = solution.patches[i];
    const auto& b = solution.radiosity[i];
    std::snprintf(row, sizeof row, "%zu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i,
                  scene.materials[p.material].name.c_str(), p.area, p.centroid.x, p.centroid.y, p.centroid.z,
                  b[0], b[1], b[2]);
    text += row;
  }
  return text;
}

std::string jsonSummaryText(const Solution& solution, const SolverOptions& options, const std::string& scene,
                            const ProgramStageSeconds& program, double wallSeconds) {
  const RunSummary& s = solution.summary;
  nlohmann::ordered_json json;
  json["scene"] = scene;
  json["patches"] = s.patches;
  json["channels"] = s.channels;
  json["seed"] = options.seed;
  json["unshot"] = wordFor(options.unshot);
  json["share_by"] = wordFor(options.shareBy);
  json["first_shot_rays"] = s.firstShotRays;
  json["lines_cast"] = s.linesCast;
  json["hits"] = s.transfersStored;
  json["iterations"] = s.iterations;
  json["emitted_power"] = s.emittedPower;
  json["unshot_power_left"] = s.unshotPowerLeft;
  json["unshot_fraction_left"] = s.unshotPowerLeft / s.emittedPower;
  json["stranded_power"] = s.strandedPower;
  // Every stage in the order it runs; set-up is everything before the first shot.
  const double setup = program.load + program.checks + s.meshSeconds + s.prepareSeconds + s.bvhSeconds;
  json["stage_seconds"] = {{"load", program.load},       {"checks", program.checks},
                           {"mesh", s.meshSeconds},       {"prepare", s.prepareSeconds},
                           {"bvh", s.bvhSeconds},         {"first_shot", s.firstShotSeconds},
                           {"cast_lines", s.castSeconds}, {"iterations", s.iterationSeconds},
                           {"output", program.output}};
  json["setup_seconds"] = setup;
  json["wall_seconds"] = wallSeconds;
  const HierarchySummary& h = s.hierarchy;
  nlohmann::ordered_json hierarchy;
  hierarchy["on"] = h.hierarchical;
  hierarchy["reason"] = h.reason;
  if (h.hierarchical) {
    hierarchy["levels"] = h.levels;
    hierarchy["boxes"] = h.boxes;
    hierarchy["vp_grid"] = h.vpGrid;
    hierarchy["ar_grid"] = h.arGrid;
    hierarchy["virtual_patches"] = h.virtualPatches;
    hierarchy["angular_regions"] = h.regions;
    hierarchy["regions_without_lines"] = h.regionsWithoutLines;
    hierarchy["mean_transmittance"] = h.meanTransmittance;
    hierarchy["line_sharing"] = sharingRule(options.hierarchy.sharing);
    nlohmann::ordered_json subscenes = nlohmann::ordered_json::array();
    for (const auto& sub : h.subscenes)
      subscenes.push_back({{"level", sub.level},
                           {"parent", sub.parent},
                           {"lines", sub.lines},
                           {"patches", sub.patches},
                           {"inner_boxes", sub.innerBoxes},
                           {"empty", sub.empty},
                           {"lo", {sub.lo.x, sub.lo.y, sub.lo.z}},
                           {"hi", {sub.hi.x, sub.hi.y, sub.hi.z}}});
    hierarchy["subscenes"] = subscenes;
  }
  json["hierarchy"] = hierarchy;
  json["effects"] = s.effects;
  return json.dump(2) + "\n";
}

Camera defaultCamera(const Scene& scene, const Solution& solution) {
  if (scene.camera) return *scene.camera;
  const BoundingSphere sphere = boundingSphere(solution.patches);
  Camera camera;
  camera.target = sphere.centre;
  camera.verticalFovDegrees = 45;
  camera.eye = sphere.centre + Vec3{0, 0, 1} * (sphere.radius / std::tan(0.5 * 45 * M_PI / 180));
  return camera;
}

Rendering render(const Solution& solution, const VertexMesh& mesh, const Camera& camera, int width, int height) {
  const EmbreeScene bvh(solution.patches);
  const Vec3 forward = normalize(camera.target - camera.eye);
  const Vec3 right = normalize(cross(forward, camera.up));
  const Vec3 up = cross(right, forward);
  const double halfHeight = std::tan(0.5 * camera.verticalFovDegrees * M_PI / 180);
  const double halfWidth = halfHeight * width / height;

  Rendering rendering;
  rendering.width = width;
  rendering.height = height;
  rendering.pixels.assign(size_t(width) * height, {});
  std::vector<double> luminance;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double sx = (2 * (x + 0.5) / width - 1) * halfWidth;
      const double sy = (1 - 2 * (y + 0.5) / height) * halfHeight;
      const Vec3 direction = normalize(forward + right * sx + up * sy);
      const RayHit hit = bvh.firstHit(camera.eye, direction, 1e30);
      if (hit.patch < 0) continue;
      const Patch& p = solution.patches[hit.patch];
      if (dot(p.normal, direction) >= 0) continue;  // the back of a one-sided face is black
      auto& pixel = rendering.pixels[size_t(y) * width + x];
      pixel = interpolatedRadiosity(mesh, hit.patch, camera.eye + direction * hit.distance);
      luminance.push_back(0.2126 * pixel[0] + 0.7152 * pixel[1] + 0.0722 * pixel[2]);
    }
  if (!luminance.empty()) {
    const size_t at = luminance.size() * 95 / 100;
    std::nth_element(luminance.begin(), luminance.begin() + at, luminance.end());
    rendering.tone.white = std::max(luminance[at], 1e-30);
  }
  return rendering;
}

std::string pngBytes(const Rendering& rendering) {
  std::vector<unsigned char> rgb(rendering.pixels.size() * 3);
  for (size_t i = 0; i < rendering.pixels.size(); ++i)
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = rendering.tone.srgb(rendering.pixels[i][k]);
  // Encoded in memory: stbi_write_png to a file does not report a failed write.
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &png, rendering.width, rendering.height, 3, rgb.data(), rendering.width * 3))
    throw std::runtime_error("cannot encode the PNG image");
  return png;
}

namespace {

namespace fs = std::filesystem;

std::string withReason(const std::string& what) { return what + ": " + std::strerror(errno); }

// The file that `path` names with every symbolic link followed (for comparing files), whether
// or not it exists yet.
fs::path resolvedFile(const std::string& path) {
  std::error_code error;
  fs::path file = fs::exists(path, error) ? fs::canonical(path, error) : fs::weakly_canonical(path, error);
  return error ? fs::absolute(path) : file;
}

bool sameFile(const fs::path& a, const fs::path& b) {
  std::error_code error;
  return a == b || fs::equivalent(a, b, error);  // equivalent: hard links too
}

// Fails unless `folder` takes a new file: it exists, is a folder, and a file can be made there
// (tried, not judged by permission bits, which root does not obey and a read-only mount
// ignores).
void requireFolderTakesFiles(const fs::path& folder, const std::string& where) {
  std::string probe = (folder / ".multipath-probe-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0) throw InputError(withReason(where + ": cannot create a file in " + folder.string()));
  close(fd);
  unlink(probe.c_str());
}

// Gives `fd` the permission bits `mode`, writes all of `bytes` to it, syncs and closes it;
// false (errno set) on any failure.
bool fillAndClose(int fd, const std::string& bytes, mode_t mode) {
  size_t done = 0;
  bool ok = fchmod(fd, mode) == 0;
  while (ok && done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR) continue;
    ok = wrote > 0;
    if (ok) done += size_t(wrote);
  }
  ok = ok && fsync(fd) == 0;  // a full disk may only tell here
  const int savedErrno = errno;
  const bool closed = close(fd) == 0;
  if (!ok) errno = savedErrno;
  return ok && closed;
}

// The permission bits the output gets: those of the file it replaces, else what a new file gets.
mode_t outputMode(const std::string& target) {
  struct stat existing;
  if (stat(target.c_str(), &existing) == 0) return existing.st_mode & 07777;
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

}  // namespace

OutputFiles::OutputFiles(const std::vector<Request>& requests, const std::vector<std::string>& inputs) {
  std::vector<std::pair<fs::path, std::string>> taken;  // file, what it is (for the message)
  for (const auto& input : inputs) taken.push_back({resolvedFile(input), "the input file " + input});
  for (const Request& request : requests) {
    if (request.path.empty()) continue;
    const std::string where = request.option + " " + request.path;
    std::error_code error;
    const fs::file_status link = fs::symlink_status(request.path, error);
    const fs::file_status file = fs::status(request.path, error);
    if (fs::is_symlink(link) && !fs::exists(file))
      throw InputError(where + ": a symbolic link to a missing file");
    if (fs::is_directory(file) || fs::path(request.path).filename().empty())
      throw InputError(where + ": names a folder, not a file");
    // Outputs are renamed over their target: that would replace a device or a pipe, not write to it.
    if (fs::exists(file) && !fs::is_regular_file(file))
      throw InputError(where + ": not a regular file (outputs are written beside it and renamed over it)");
    const fs::path target = resolvedFile(request.path);
    for (const auto& [other, what] : taken)
      if (sameFile(target, other)) throw InputError(where + ": the same file as " + what);
    requireFolderTakesFiles(target.parent_path(), where);
    taken.push_back({target, request.option + " " + request.path});
    outputs_.push_back({request.option, request.path, target.string(), ""});
  }
}

OutputFiles::~OutputFiles() {
  for (const Output& output : outputs_)
    if (!output.temporary.empty()) unlink(output.temporary.c_str());
}

bool OutputFiles::wanted(const std::string& option) const {
  return std::any_of(outputs_.begin(), outputs_.end(), [&](const Output& o) { return o.option == option; });
}

OutputFiles::Output& OutputFiles::find(const std::string& option, const std::string* path) {
  for (Output& output : outputs_)
    if (output.option == option && (!path || output.given == *path)) return output;
  throw std::logic_error("OutputFiles: " + option + (path ? " " + *path : "") + " was not asked for");
}

void OutputFiles::write(const std::string& option, const std::string& bytes) {
  writeTo(find(option, nullptr), bytes);
}

void OutputFiles::write(const std::string& option, const std::string& path, const std::string& bytes) {
  writeTo(find(option, &path), bytes);
}

void OutputFiles::writeTo(Output& output, const std::string& bytes) {
  const std::string where = output.option + " " + output.given;
  std::string temporary = output.target + ".tmp-XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) throw std::runtime_error(withReason(where + ": cannot create a temporary file beside it"));
  output.temporary = temporary;  // removed by the destructor unless published
  if (!fillAndClose(fd, bytes, outputMode(output.target)))
    throw std::runtime_error(withReason(where + ": cannot write " + temporary));
}

void OutputFiles::publish() {
  for (const Output& output : outputs_)
    if (output.temporary.empty()) throw std::logic_error("OutputFiles: " + output.option + " was not written");
  for (Output& output : outputs_) {
    if (std::rename(output.temporary.c_str(), output.target.c_str()) != 0)
      throw std::runtime_error(withReason(output.option + " " + output.given + ": cannot rename " +
                                          output.temporary + " onto it"));
    output.temporary.clear();
  }
}

}  // namespace radiosity
