#include "core/io/RunFile.h"
#include "core/io/RunFileError.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "core/InputError.h"
#include "core/record/RunChannels.h"

namespace rotorsim {
namespace {

constexpr int kFormatVersion = 4;

// HDF5 prints its error stack to stderr by default; failures here become exceptions with
// a message instead. The setting is per thread in a thread-safe libhdf5.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// The operating system's error under a failed HDF5 call (0 if none): HDF5's file driver puts
// "errno = 28, error message = 'No space left on device'" into its error stack, which is
// still the failed call's when this runs.
herr_t findErrno(unsigned, const H5E_error2_t* e, void* out) {
  int& err = *static_cast<int*>(out);
  const char* at = e->desc ? std::strstr(e->desc, "errno = ") : nullptr;
  if (at && err == 0) err = std::atoi(at + 8);
  return 0;
}

[[noreturn]] void fail(const char* what, const std::string& where) {
  int err = 0;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, findErrno, &err);
  throw RunFileError(fmt::format("HDF5: {} failed for {}{}", what, where,
                                 err ? fmt::format(" ({})", std::strerror(err)) : std::string()),
                     err);
}
hid_t check(hid_t id, const char* what, const std::string& where) {
  if (id < 0) fail(what, where);
  return id;
}
void checkStatus(herr_t status, const char* what, const std::string& where) {
  if (status < 0) fail(what, where);
}

// Closes an HDF5 handle of any kind when it goes out of scope.
struct Handle {
  hid_t id = H5I_INVALID_HID;
  Handle() = default;
  explicit Handle(hid_t h) : id(h) {}
  Handle(Handle&& o) noexcept : id(o.id) { o.id = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id, o.id);
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id >= 0) closeAny(id);
  }
  static void closeAny(hid_t h) {
    switch (H5Iget_type(h)) {
      case H5I_FILE: H5Fclose(h); break;
      case H5I_GROUP: H5Gclose(h); break;
      case H5I_DATASET: H5Dclose(h); break;
      case H5I_DATASPACE: H5Sclose(h); break;
      case H5I_DATATYPE: H5Tclose(h); break;
      case H5I_ATTR: H5Aclose(h); break;
      case H5I_GENPROP_LST: H5Pclose(h); break;
      default: break;
    }
  }
  operator hid_t() const { return id; }
};

Handle stringType() {
  Handle t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t, H5T_VARIABLE);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

void writeStringAttr(hid_t loc, const char* name, const std::string& value) {
  if (H5Aexists(loc, name) > 0) H5Adelete(loc, name);
  Handle type = stringType();
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(check(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "H5Acreate", name));
  const char* p = value.c_str();
  checkStatus(H5Awrite(attr, type, &p), "H5Awrite", name);
}

template <class T>
void writeScalarAttr(hid_t loc, const char* name, hid_t type, T value) {
  if (H5Aexists(loc, name) > 0) {
    Handle attr(check(H5Aopen(loc, name, H5P_DEFAULT), "H5Aopen", name));
    checkStatus(H5Awrite(attr, type, &value), "H5Awrite", name);
    return;
  }
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr(check(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "H5Acreate", name));
  checkStatus(H5Awrite(attr, type, &value), "H5Awrite", name);
}

std::string readStringAttr(hid_t loc, const char* name, const std::string& file) {
  if (H5Aexists(loc, name) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (attribute '{}' missing)", file, name));
  Handle attr(check(H5Aopen(loc, name, H5P_DEFAULT), "H5Aopen", name));
  Handle type = stringType();
  char* p = nullptr;
  checkStatus(H5Aread(attr, type, &p), "H5Aread", name);
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

double readDoubleAttr(hid_t loc, const char* name, const std::string& file) {
  if (H5Aexists(loc, name) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (attribute '{}' missing)", file, name));
  Handle attr(check(H5Aopen(loc, name, H5P_DEFAULT), "H5Aopen", name));
  double v = 0;
  checkStatus(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), "H5Aread", name);
  return v;
}

int readIntAttr(hid_t loc, const char* name, const std::string& file) {
  if (H5Aexists(loc, name) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (attribute '{}' missing)", file, name));
  Handle attr(check(H5Aopen(loc, name, H5P_DEFAULT), "H5Aopen", name));
  int v = 0;
  checkStatus(H5Aread(attr, H5T_NATIVE_INT, &v), "H5Aread", name);
  return v;
}

void writeStringDataset(hid_t loc, const char* name, const std::vector<std::string>& values,
                        bool scalar) {
  Handle type = stringType();
  std::vector<const char*> ptrs;
  for (const auto& v : values) ptrs.push_back(v.c_str());
  const hsize_t n = values.size();
  Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
  Handle ds(check(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                  "H5Dcreate", name));
  if (!ptrs.empty()) checkStatus(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "H5Dwrite", name);
}

std::vector<std::string> readStringDataset(hid_t loc, const char* name, const std::string& file) {
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (dataset '{}' missing)", file, name));
  Handle ds(check(H5Dopen2(loc, name, H5P_DEFAULT), "H5Dopen", name));
  Handle space(H5Dget_space(ds));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<char*> ptrs(static_cast<std::size_t>(std::max<hssize_t>(n, 0)), nullptr);
  std::vector<std::string> out;
  if (ptrs.empty()) return out;
  Handle type = stringType();
  checkStatus(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()), "H5Dread", name);
  for (char* p : ptrs) out.emplace_back(p ? p : "");
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptrs.data());
  return out;
}

// An extendible dataset of rank 1 (columns == 0) or 2 ([n, columns]), chunked by rows.
Handle createSeries(hid_t loc, const char* name, hid_t type, std::size_t columns, hsize_t chunkRows) {
  const int rank = columns == 0 ? 1 : 2;
  hsize_t dims[2] = {0, columns}, maxdims[2] = {H5S_UNLIMITED, columns};
  hsize_t chunk[2] = {chunkRows, std::max<hsize_t>(columns, 1)};
  Handle space(H5Screate_simple(rank, dims, maxdims));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl, rank, chunk);
  return Handle(check(H5Dcreate2(loc, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                      "H5Dcreate", name));
}

Handle createField(hid_t loc, const char* name, int nPhi, int nZ) {
  hsize_t dims[3] = {0, hsize_t(nPhi), hsize_t(nZ)};
  hsize_t maxdims[3] = {H5S_UNLIMITED, hsize_t(nPhi), hsize_t(nZ)};
  hsize_t chunk[3] = {1, hsize_t(nPhi), hsize_t(nZ)};
  Handle space(H5Screate_simple(3, dims, maxdims));
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl, 3, chunk);
  // Level-1 deflate: the F fields are mostly 1.0 and shrink several-fold at little cost.
  if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 1);
  return Handle(check(H5Dcreate2(loc, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                      "H5Dcreate", name));
}

// Writes rows [row0, row0 + rows) of a rank-1/2/3 dataset from contiguous memory.
void writeRows(hid_t ds, hid_t memType, hsize_t row0, hsize_t rows, const void* data, const char* name) {
  Handle fspace0(H5Dget_space(ds));
  const int rank = H5Sget_simple_extent_ndims(fspace0);
  hsize_t dims[3] = {0, 0, 0};
  H5Sget_simple_extent_dims(fspace0, dims, nullptr);
  dims[0] = row0 + rows;
  checkStatus(H5Dset_extent(ds, dims), "H5Dset_extent", name);
  Handle fspace(H5Dget_space(ds));
  hsize_t start[3] = {row0, 0, 0}, count[3] = {rows, dims[1], dims[2]};
  checkStatus(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr), "select", name);
  Handle mspace(H5Screate_simple(rank, count, nullptr));
  checkStatus(H5Dwrite(ds, memType, mspace, fspace, H5P_DEFAULT, data), "H5Dwrite", name);
}

template <class T>
std::vector<T> readAll(hid_t loc, const char* name, hid_t memType, const std::string& file) {
  if (H5Lexists(loc, name, H5P_DEFAULT) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (dataset '{}' missing)", file, name));
  Handle ds(check(H5Dopen2(loc, name, H5P_DEFAULT), "H5Dopen", name));
  Handle space(H5Dget_space(ds));
  std::vector<T> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  if (!out.empty()) checkStatus(H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "H5Dread", name);
  return out;
}

// The dataset's columns: 0 = rank 1 (a per-sample channel), else [n, columns].
std::size_t fileColumnsOf(ChannelShape shape, const RunLayout& l) {
  return shape == ChannelShape::PerSample ? 0 : columnsOf(shape, l);
}

template <class T>
hid_t nativeType() {
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else return H5T_NATIVE_DOUBLE;
}

RunLayout readLayout(hid_t file, const std::string& path) {
  if (H5Lexists(file, "meta", H5P_DEFAULT) <= 0 || H5Lexists(file, "timeseries", H5P_DEFAULT) <= 0)
    throw InputError(fmt::format("{}: not a rotorsim run file (no /meta or /timeseries)", path));
  Handle meta(check(H5Gopen2(file, "meta", H5P_DEFAULT), "H5Gopen", "/meta"));
  Handle ts(check(H5Gopen2(file, "timeseries", H5P_DEFAULT), "H5Gopen", "/timeseries"));
  RunLayout l;
  l.sampleRate = readDoubleAttr(meta, "sample_rate_Hz", path);
  l.fieldInterval = readDoubleAttr(meta, "field_interval_s", path);
  l.dofNames = readStringDataset(ts, "dof_names", path);
  l.ringNames = readStringDataset(ts, "ring_names", path);
  l.filmNames = readStringDataset(ts, "film_names", path);
  if (!l.filmNames.empty()) {
    Handle fields(check(H5Gopen2(file, "fields", H5P_DEFAULT), "H5Gopen", "/fields"));
    for (const auto& name : l.filmNames) {
      Handle g(check(H5Gopen2(fields, name.c_str(), H5P_DEFAULT), "H5Gopen", name));
      l.filmCellsCircumferential.push_back(readIntAttr(g, "N_phi", path));
      l.filmCellsAxial.push_back(readIntAttr(g, "N_z", path));
      // Readers size buffers by these: a damaged value must not become a huge allocation.
      for (const auto& [attr, cells] : {std::pair{"N_phi", l.filmCellsCircumferential.back()},
                                        std::pair{"N_z", l.filmCellsAxial.back()}})
        if (cells < 1 || cells > 65536)
          throw InputError(fmt::format("{}: damaged run file (/fields/{} {} = {}: must be in [1, 65536])", path, name,
                                       attr, cells));
      if (H5Aexists(g, "radius_m") > 0) {
        RunFilmGeometry geo;
        geo.bearing = readStringAttr(g, "bearing", path);
        geo.radius = readDoubleAttr(g, "radius_m", path);
        geo.length = readDoubleAttr(g, "length_m", path);
        geo.clearance = readDoubleAttr(g, "clearance_m", path);
        geo.innerX = readStringAttr(g, "inner_x", path);
        geo.innerY = readStringAttr(g, "inner_y", path);
        geo.outerX = readStringAttr(g, "outer_x", path);
        geo.outerY = readStringAttr(g, "outer_y", path);
        l.filmGeometry.push_back(std::move(geo));
      }
    }
    // All or none: a file with geometry on only some films is not one this writer made.
    if (!l.filmGeometry.empty() && l.filmGeometry.size() != l.filmNames.size())
      throw InputError(fmt::format("{}: film geometry on only {} of {} films", path,
                                   l.filmGeometry.size(), l.filmNames.size()));
  }
  return l;
}

void writeGeometry(hid_t group, const RunFilmGeometry& geo) {
  writeStringAttr(group, "bearing", geo.bearing);
  writeScalarAttr(group, "radius_m", H5T_NATIVE_DOUBLE, geo.radius);
  writeScalarAttr(group, "length_m", H5T_NATIVE_DOUBLE, geo.length);
  writeScalarAttr(group, "clearance_m", H5T_NATIVE_DOUBLE, geo.clearance);
  writeStringAttr(group, "inner_x", geo.innerX);
  writeStringAttr(group, "inner_y", geo.innerY);
  writeStringAttr(group, "outer_x", geo.outerX);
  writeStringAttr(group, "outer_y", geo.outerY);
}

constexpr const char* kCheckpointSlots[2] = {"checkpoint_0", "checkpoint_1"};

struct SlotState {
  bool exists = false, valid = false;
  int sequence = 0;
};

SlotState slotState(hid_t file, int slot) {
  SlotState st;
  if (H5Lexists(file, kCheckpointSlots[slot], H5P_DEFAULT) <= 0) return st;
  st.exists = true;
  Handle g(H5Gopen2(file, kCheckpointSlots[slot], H5P_DEFAULT));
  if (g.id < 0 || H5Aexists(g, "valid") <= 0 || H5Aexists(g, "sequence") <= 0) return st;
  int valid = 0, seq = 0;
  {
    Handle a(H5Aopen(g, "valid", H5P_DEFAULT));
    H5Aread(a, H5T_NATIVE_INT, &valid);
  }
  {
    Handle a(H5Aopen(g, "sequence", H5P_DEFAULT));
    H5Aread(a, H5T_NATIVE_INT, &seq);
  }
  st.valid = valid == 1;
  st.sequence = seq;
  return st;
}

}  // namespace

// ---------------------------------------------------------------------------------------

struct RunFileWriter::Impl {
  std::string path;
  Handle file, meta, series, fields;
  struct Channel {
    Handle ds;
    std::size_t columns = 0;  // 0 = rank 1
    bool bytes = false;       // uint8 channel
    std::vector<double> block;
    std::vector<std::uint8_t> blockBytes;
  };
  Channel channels[kRunChannelCount];  // same order as kRunChannels
  struct Film {
    Handle group, p, F, h, time;  // h: created with the first snapshot that has a gap
    hsize_t snapshots = 0;
  };
  std::vector<Film> films;
  int blockSamples = 256;
  int checkpointSequence = 0;  // sequence number of the newest checkpoint written
  double lastTime = 0.0;
  bool finished = false;

  void allocateBlocks(const RunLayout& l) {
    forEachRunChannel([&](const auto& c, std::size_t i) {
      auto& ch = channels[i];
      ch.columns = fileColumnsOf(c.shape, l);
      ch.bytes = std::is_same_v<typename std::remove_cvref_t<decltype(c)>::value_type, std::uint8_t>;
      const std::size_t width = std::max<std::size_t>(ch.columns, 1);
      if (ch.bytes) ch.blockBytes.assign(width * blockSamples, 0);
      else ch.block.assign(width * blockSamples, 0.0);
    });
  }
};

RunFileWriter::RunFileWriter(Impl* impl) : impl_(impl) {}

RunFileWriter::RunFileWriter(RunFileWriter&& o) noexcept
    : impl_(o.impl_), layout_(std::move(o.layout_)), written_(o.written_), buffered_(o.buffered_) {
  o.impl_ = nullptr;
}

RunFileWriter::RunFileWriter(const std::string& path, const RunLayout& layout, const RunMeta& meta,
                             int blockSamples)
    : layout_(layout) {
  const std::size_t nf = layout.filmNames.size();
  if (layout.filmCellsCircumferential.size() != nf || layout.filmCellsAxial.size() != nf)
    throw std::invalid_argument("RunFileWriter: one grid size per film needed");
  if (!layout.filmGeometry.empty() && layout.filmGeometry.size() != nf)
    throw std::invalid_argument("RunFileWriter: film geometry must be empty or one per film");
  for (const auto& n : layout.filmNames)
    if (n.empty() || n.find('/') != std::string::npos || n == ".")
      throw std::invalid_argument("RunFileWriter: film name '" + n + "' is not a valid group name");
  QuietHdf5 quiet;
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->blockSamples = std::max(blockSamples, 1);
  impl->file = Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (impl->file.id < 0)
    throw InputError(fmt::format("{}: cannot create the run file (is the folder writable?)", path));
  impl->meta = Handle(check(H5Gcreate2(impl->file, "meta", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate", "/meta"));
  writeScalarAttr(impl->meta, "format_version", H5T_NATIVE_INT, kFormatVersion);
  writeStringAttr(impl->meta, "program_version", meta.programVersion);
  writeStringAttr(impl->meta, "model", meta.model);
  writeStringAttr(impl->meta, "status", "interrupted");
  writeScalarAttr(impl->meta, "stop_time_s", H5T_NATIVE_DOUBLE, 0.0);
  writeScalarAttr(impl->meta, "sample_rate_Hz", H5T_NATIVE_DOUBLE, layout.sampleRate);
  writeScalarAttr(impl->meta, "field_interval_s", H5T_NATIVE_DOUBLE, layout.fieldInterval);
  writeStringDataset(impl->meta, "config_toml", {meta.configToml}, true);
  if (!meta.settingsJson.empty()) writeStringAttr(impl->meta, "settings", meta.settingsJson);

  impl->series = Handle(check(H5Gcreate2(impl->file, "timeseries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate", "/timeseries"));
  writeStringDataset(impl->series, "dof_names", layout.dofNames, false);
  writeStringDataset(impl->series, "ring_names", layout.ringNames, false);
  writeStringDataset(impl->series, "film_names", layout.filmNames, false);
  impl->allocateBlocks(layout);
  const hsize_t chunkRows = static_cast<hsize_t>(impl->blockSamples);
  forEachRunChannel([&](const auto& c, std::size_t i) {
    auto& ch = impl->channels[i];
    if (c.shape != ChannelShape::PerSample && ch.columns == 0) return;  // no such columns: omitted
    ch.ds = createSeries(impl->series, c.name, ch.bytes ? H5T_NATIVE_UINT8 : H5T_NATIVE_DOUBLE,
                         ch.columns, chunkRows);
  });
  impl->fields = Handle(check(H5Gcreate2(impl->file, "fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate", "/fields"));
  for (std::size_t f = 0; f < nf; ++f) {
    Impl::Film film;
    const auto& name = layout.filmNames[f];
    film.group = Handle(check(H5Gcreate2(impl->fields, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate", name));
    writeScalarAttr(film.group, "N_phi", H5T_NATIVE_INT, layout.filmCellsCircumferential[f]);
    writeScalarAttr(film.group, "N_z", H5T_NATIVE_INT, layout.filmCellsAxial[f]);
    if (!layout.filmGeometry.empty()) writeGeometry(film.group, layout.filmGeometry[f]);
    film.time = createSeries(film.group, "time_s", H5T_NATIVE_DOUBLE, 0, 64);
    film.p = createField(film.group, "p_Pa", layout.filmCellsCircumferential[f], layout.filmCellsAxial[f]);
    film.F = createField(film.group, "F", layout.filmCellsCircumferential[f], layout.filmCellsAxial[f]);
    impl->films.push_back(std::move(film));
  }
  checkStatus(H5Fflush(impl->file, H5F_SCOPE_LOCAL), "H5Fflush", path);
  impl_ = impl.release();
}

RunFileWriter RunFileWriter::reopen(const std::string& path, double resumeTime, int blockSamples) {
  QuietHdf5 quiet;
  if (!std::filesystem::exists(path) || H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(fmt::format("{}: no run file to resume (missing or not HDF5)", path));
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->blockSamples = std::max(blockSamples, 1);
  impl->file = Handle(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  if (impl->file.id < 0) throw InputError(fmt::format("{}: cannot open the run file for writing", path));
  RunLayout layout = readLayout(impl->file, path);
  impl->meta = Handle(check(H5Gopen2(impl->file, "meta", H5P_DEFAULT), "H5Gopen", "/meta"));
  impl->series = Handle(check(H5Gopen2(impl->file, "timeseries", H5P_DEFAULT), "H5Gopen", "/timeseries"));
  impl->fields = Handle(check(H5Gopen2(impl->file, "fields", H5P_DEFAULT), "H5Gopen", "/fields"));
  impl->allocateBlocks(layout);
  // Keep the samples up to resumeTime (times increase along the file).
  const auto time = readAll<double>(impl->series, "time_s", H5T_NATIVE_DOUBLE, path);
  const hsize_t keep = static_cast<hsize_t>(
      std::upper_bound(time.begin(), time.end(), resumeTime) - time.begin());
  forEachRunChannel([&](const auto& c, std::size_t i) {
    auto& ch = impl->channels[i];
    if (c.shape != ChannelShape::PerSample && ch.columns == 0) return;
    // A channel newer than the file's format stays absent (its rows written are dropped).
    if (c.optional() && H5Lexists(impl->series, c.name, H5P_DEFAULT) <= 0) return;
    ch.ds = Handle(check(H5Dopen2(impl->series, c.name, H5P_DEFAULT), "H5Dopen", c.name));
    hsize_t dims[2] = {keep, ch.columns};
    checkStatus(H5Dset_extent(ch.ds, dims), "H5Dset_extent", c.name);
  });
  for (const auto& name : layout.filmNames) {
    Impl::Film film;
    film.group = Handle(check(H5Gopen2(impl->fields, name.c_str(), H5P_DEFAULT), "H5Gopen", name));
    film.time = Handle(check(H5Dopen2(film.group, "time_s", H5P_DEFAULT), "H5Dopen", name));
    film.p = Handle(check(H5Dopen2(film.group, "p_Pa", H5P_DEFAULT), "H5Dopen", name));
    film.F = Handle(check(H5Dopen2(film.group, "F", H5P_DEFAULT), "H5Dopen", name));
    if (H5Lexists(film.group, "h_m", H5P_DEFAULT) > 0)
      film.h = Handle(check(H5Dopen2(film.group, "h_m", H5P_DEFAULT), "H5Dopen", name));
    const auto t = readAll<double>(film.group, "time_s", H5T_NATIVE_DOUBLE, path);
    film.snapshots = static_cast<hsize_t>(std::upper_bound(t.begin(), t.end(), resumeTime) - t.begin());
    hsize_t d1[1] = {film.snapshots};
    checkStatus(H5Dset_extent(film.time, d1), "H5Dset_extent", name);
    for (hid_t ds : {film.p.id, film.F.id, film.h.id}) {
      if (ds < 0) continue;
      Handle sp(H5Dget_space(ds));
      hsize_t d3[3];
      H5Sget_simple_extent_dims(sp, d3, nullptr);
      d3[0] = film.snapshots;
      checkStatus(H5Dset_extent(ds, d3), "H5Dset_extent", name);
    }
    impl->films.push_back(std::move(film));
  }
  for (int slot = 0; slot < 2; ++slot)
    impl->checkpointSequence = std::max(impl->checkpointSequence, slotState(impl->file, slot).sequence);
  impl->lastTime = keep > 0 ? time[keep - 1] : 0.0;
  writeStringAttr(impl->meta, "status", "interrupted");
  writeScalarAttr(impl->meta, "stop_time_s", H5T_NATIVE_DOUBLE, impl->lastTime);
  checkStatus(H5Fflush(impl->file, H5F_SCOPE_LOCAL), "H5Fflush", path);
  RunFileWriter w(impl.release());
  w.layout_ = std::move(layout);
  w.written_ = keep;
  return w;
}

RunFileWriter::~RunFileWriter() {
  if (!impl_) return;
  QuietHdf5 quiet;  // closing a file on a full disk fails too: no error stack on stderr
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; the file keeps what the last successful flush wrote.
  }
  delete impl_;  // Handles close datasets, groups, then the file
}

void RunFileWriter::appendSample(const RunSample& s) {
  bool matches = true;
  forEachRunChannel([&](const auto& c, std::size_t) {
    matches = matches && valuesIn(s.*c.inSample).size() == columnsOf(c.shape, layout_);
  });
  if (!matches) throw std::invalid_argument("RunFileWriter::appendSample: sample does not match the layout");
  const std::size_t r = buffered_;
  forEachRunChannel([&](const auto& c, std::size_t i) {
    Impl::Channel& ch = impl_->channels[i];
    const auto values = valuesIn(s.*c.inSample);
    if (values.empty()) return;
    if constexpr (std::is_same_v<typename std::remove_cvref_t<decltype(c)>::value_type, std::uint8_t>)
      std::copy(values.begin(), values.end(), ch.blockBytes.begin() + r * values.size());
    else
      std::copy(values.begin(), values.end(), ch.block.begin() + r * values.size());
  });
  impl_->lastTime = s.time;
  if (++buffered_ >= static_cast<std::size_t>(impl_->blockSamples)) flush();
}

void RunFileWriter::flush() {
  QuietHdf5 quiet;
  if (buffered_ > 0) {
    forEachRunChannel([&](const auto& c, std::size_t i) {
      auto& ch = impl_->channels[i];
      if (ch.ds.id < 0) return;
      if (ch.bytes)
        writeRows(ch.ds, H5T_NATIVE_UINT8, written_, buffered_, ch.blockBytes.data(), c.name);
      else
        writeRows(ch.ds, H5T_NATIVE_DOUBLE, written_, buffered_, ch.block.data(), c.name);
    });
    written_ += buffered_;
    buffered_ = 0;
  }
  writeScalarAttr(impl_->meta, "stop_time_s", H5T_NATIVE_DOUBLE, impl_->lastTime);
  checkStatus(H5Fflush(impl_->file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
}

void RunFileWriter::appendFields(int film, double time, std::span<const double> p,
                                 std::span<const double> F, std::span<const double> h, bool flush) {
  if (film < 0 || film >= static_cast<int>(impl_->films.size()))
    throw std::invalid_argument("RunFileWriter::appendFields: no such film");
  const std::size_t cells = static_cast<std::size_t>(layout_.filmCellsCircumferential[film]) *
                            static_cast<std::size_t>(layout_.filmCellsAxial[film]);
  if (p.size() != cells || F.size() != cells)
    throw std::invalid_argument("RunFileWriter::appendFields: field size does not match the grid");
  if (!h.empty() && h.size() != cells)
    throw std::invalid_argument("RunFileWriter::appendFields: gap size does not match the grid");
  QuietHdf5 quiet;
  auto& f = impl_->films[film];
  const std::string& name = layout_.filmNames[film];
  // h_m rows must line up with time_s rows: a gap with every snapshot of the film or none.
  if (h.empty() != (f.h.id < 0) && !(f.h.id < 0 && f.snapshots == 0))
    throw std::invalid_argument("RunFileWriter::appendFields: give the gap with every snapshot of a film or with none");
  if (!h.empty() && f.h.id < 0)
    f.h = createField(f.group, "h_m", layout_.filmCellsCircumferential[film], layout_.filmCellsAxial[film]);
  writeRows(f.time, H5T_NATIVE_DOUBLE, f.snapshots, 1, &time, name.c_str());
  writeRows(f.p, H5T_NATIVE_DOUBLE, f.snapshots, 1, p.data(), name.c_str());
  writeRows(f.F, H5T_NATIVE_DOUBLE, f.snapshots, 1, F.data(), name.c_str());
  if (!h.empty()) writeRows(f.h, H5T_NATIVE_DOUBLE, f.snapshots, 1, h.data(), name.c_str());
  ++f.snapshots;
  // A flush writes every open dataset's cached chunks: once per snapshot instant, not once
  // per film, was 8 % of the lumped short-bearing run-up (docs/results.md).
  if (flush) checkStatus(H5Fflush(impl_->file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
}

void RunFileWriter::finish(const std::string& status, double stopTime) {
  flush();
  QuietHdf5 quiet;
  impl_->lastTime = stopTime;
  writeStringAttr(impl_->meta, "status", status);
  writeScalarAttr(impl_->meta, "stop_time_s", H5T_NATIVE_DOUBLE, stopTime);
  checkStatus(H5Fflush(impl_->file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
  impl_->finished = true;
}

void RunFileWriter::writeCheckpoint(const RunCheckpoint& cp) {
  if (cp.names.size() != cp.values.size())
    throw std::invalid_argument("writeCheckpoint: one value array per name");
  for (const auto& n : cp.names)
    if (n.empty() || n == "names" || n.find('/') != std::string::npos || n == ".")
      throw std::invalid_argument("writeCheckpoint: '" + n + "' is not a valid part name");
  flush();
  QuietHdf5 quiet;
  const hid_t file = impl_->file;
  // Overwrite the older (or an invalid / missing) slot; the other stays the fallback.
  const SlotState s0 = slotState(file, 0), s1 = slotState(file, 1);
  int slot = 0;
  if (!s0.valid) slot = 0;
  else if (!s1.valid) slot = 1;
  else slot = s0.sequence <= s1.sequence ? 0 : 1;
  const char* gname = kCheckpointSlots[slot];
  Handle g(H5Lexists(file, gname, H5P_DEFAULT) > 0
               ? H5Gopen2(file, gname, H5P_DEFAULT)
               : H5Gcreate2(file, gname, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  check(g.id, "H5Gopen/H5Gcreate", gname);
  writeScalarAttr(g, "valid", H5T_NATIVE_INT, 0);
  checkStatus(H5Fflush(file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
  if (H5Lexists(g, "names", H5P_DEFAULT) > 0) H5Ldelete(g, "names", H5P_DEFAULT);
  writeStringDataset(g, "names", cp.names, false);
  for (std::size_t i = 0; i < cp.names.size(); ++i) {
    const char* name = cp.names[i].c_str();
    const auto& v = cp.values[i];
    const hsize_t n = v.size();
    if (H5Lexists(g, name, H5P_DEFAULT) > 0) {
      Handle ds(check(H5Dopen2(g, name, H5P_DEFAULT), "H5Dopen", name));
      Handle sp(H5Dget_space(ds));
      if (static_cast<hsize_t>(H5Sget_simple_extent_npoints(sp)) == n) {
        if (n > 0) checkStatus(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "H5Dwrite", name);
        continue;
      }
      H5Ldelete(g, name, H5P_DEFAULT);  // size changed: recreate
    }
    Handle sp(H5Screate_simple(1, &n, nullptr));
    Handle ds(check(H5Dcreate2(g, name, H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Dcreate", name));
    if (n > 0) checkStatus(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "H5Dwrite", name);
  }
  writeScalarAttr(g, "time_s", H5T_NATIVE_DOUBLE, cp.time);
  writeScalarAttr(g, "sequence", H5T_NATIVE_INT, ++impl_->checkpointSequence);
  checkStatus(H5Fflush(file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
  writeScalarAttr(g, "valid", H5T_NATIVE_INT, 1);
  checkStatus(H5Fflush(file, H5F_SCOPE_LOCAL), "H5Fflush", impl_->path);
}

// ---------------------------------------------------------------------------------------

namespace {
Handle openForRead(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(fmt::format("{}: no such run file", path));
  if (std::filesystem::file_size(path, ec) == 0)
    throw InputError(fmt::format("{}: empty file, not an HDF5 run file", path));
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(fmt::format("{}: not an HDF5 file", path));
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (file.id < 0) throw InputError(fmt::format("{}: cannot open the HDF5 file (damaged?)", path));
  return file;
}
}  // namespace

namespace {

RunData readRunFileUnchecked(const std::string& path) {
  QuietHdf5 quiet;
  {
    Handle file = openForRead(path);
    RunData run;
    run.layout = readLayout(file, path);
    Handle meta(check(H5Gopen2(file, "meta", H5P_DEFAULT), "H5Gopen", "/meta"));
    run.meta.programVersion = readStringAttr(meta, "program_version", path);
    run.meta.model = readStringAttr(meta, "model", path);
    run.meta.status = readStringAttr(meta, "status", path);
    run.meta.stopTime = readDoubleAttr(meta, "stop_time_s", path);
    const auto config = readStringDataset(meta, "config_toml", path);
    run.meta.configToml = config.empty() ? "" : config.front();
    if (H5Aexists(meta, "settings") > 0) run.meta.settingsJson = readStringAttr(meta, "settings", path);

    Handle ts(check(H5Gopen2(file, "timeseries", H5P_DEFAULT), "H5Gopen", "/timeseries"));
    auto& s = run.series;
    const auto& l = run.layout;
    s.time = readAll<double>(ts, "time_s", H5T_NATIVE_DOUBLE, path);
    s.samples = s.time.size();
    const std::size_t n = s.samples, nf = l.filmNames.size();
    // Every channel must hold a row per sample, or the file is inconsistent.
    forEachRunChannel([&](const auto& c, std::size_t) {
      using Value = typename std::remove_cvref_t<decltype(c)>::value_type;
      auto& values = s.*c.inSeries;
      if (static_cast<const void*>(&values) == &s.time) return;  // read above: gives the sample count
      const std::size_t columns = columnsOf(c.shape, l);
      if (c.shape != ChannelShape::PerSample && columns == 0) return;  // omitted when written
      if (c.optional() && H5Lexists(ts, c.name, H5P_DEFAULT) <= 0) return;  // older format
      values = readAll<Value>(ts, c.name, nativeType<Value>(), path);
      if (values.size() != n * columns)
        throw InputError(fmt::format("{}: inconsistent /timeseries ({} holds {} values, {} samples x {} "
                                     "columns expected: channels of different lengths)",
                                     path, c.name, values.size(), n, columns));
    });
    if (nf > 0) {
      Handle fields(check(H5Gopen2(file, "fields", H5P_DEFAULT), "H5Gopen", "/fields"));
      for (const auto& name : l.filmNames) {
        Handle g(check(H5Gopen2(fields, name.c_str(), H5P_DEFAULT), "H5Gopen", name));
        run.snapshotTimes.push_back(readAll<double>(g, "time_s", H5T_NATIVE_DOUBLE, path));
      }
    }
    return run;
  }
}

FieldSnapshot readFieldSnapshotUnchecked(const std::string& path, int film, std::size_t index) {
  QuietHdf5 quiet;
  Handle file = openForRead(path);
  const RunLayout l = readLayout(file, path);
  if (film < 0 || film >= static_cast<int>(l.filmNames.size()))
    throw InputError(fmt::format("{}: no film #{} (the file has {})", path, film, l.filmNames.size()));
  Handle fields(check(H5Gopen2(file, "fields", H5P_DEFAULT), "H5Gopen", "/fields"));
  Handle g(check(H5Gopen2(fields, l.filmNames[film].c_str(), H5P_DEFAULT), "H5Gopen", l.filmNames[film]));
  FieldSnapshot snap;
  snap.cellsCircumferential = l.filmCellsCircumferential[film];
  snap.cellsAxial = l.filmCellsAxial[film];
  const auto times = readAll<double>(g, "time_s", H5T_NATIVE_DOUBLE, path);
  if (index >= times.size())
    throw InputError(fmt::format("{}: film '{}' has {} snapshots, asked for #{}", path,
                                 l.filmNames[film], times.size(), index));
  snap.time = times[index];
  const std::size_t cells = static_cast<std::size_t>(snap.cellsCircumferential) * snap.cellsAxial;
  // The grid attributes must describe the stored fields before anything is allocated by them.
  for (const char* name : {"p_Pa", "F", "h_m"}) {
    if (H5Lexists(g, name, H5P_DEFAULT) <= 0) {
      if (std::string(name) == "h_m") continue;
      throw InputError(fmt::format("{}: damaged run file (/fields/{}/{} missing)", path, l.filmNames[film], name));
    }
    Handle ds(check(H5Dopen2(g, name, H5P_DEFAULT), "H5Dopen", name));
    Handle space(H5Dget_space(ds));
    hsize_t dims[3] = {0, 0, 0};
    const bool rank3 = H5Sget_simple_extent_ndims(space) == 3 && H5Sget_simple_extent_dims(space, dims, nullptr) == 3;
    if (!rank3 || dims[1] != hsize_t(snap.cellsCircumferential) || dims[2] != hsize_t(snap.cellsAxial))
      throw InputError(fmt::format("{}: damaged run file (/fields/{}/{} is {}x{}, its N_phi x N_z attributes say "
                                   "{}x{})",
                                   path, l.filmNames[film], name, dims[1], dims[2], snap.cellsCircumferential,
                                   snap.cellsAxial));
  }
  for (auto [name, out] : {std::pair{"p_Pa", &snap.pressure}, std::pair{"F", &snap.fraction}}) {
    Handle ds(check(H5Dopen2(g, name, H5P_DEFAULT), "H5Dopen", name));
    Handle fspace(H5Dget_space(ds));
    hsize_t start[3] = {index, 0, 0};
    hsize_t count[3] = {1, hsize_t(snap.cellsCircumferential), hsize_t(snap.cellsAxial)};
    H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
    Handle mspace(H5Screate_simple(3, count, nullptr));
    out->assign(cells, 0.0);
    checkStatus(H5Dread(ds, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, out->data()), "H5Dread", name);
  }
  if (H5Lexists(g, "h_m", H5P_DEFAULT) > 0) {
    Handle ds(check(H5Dopen2(g, "h_m", H5P_DEFAULT), "H5Dopen", "h_m"));
    Handle fspace(H5Dget_space(ds));
    hsize_t dims[3] = {0, 0, 0};
    H5Sget_simple_extent_dims(fspace, dims, nullptr);
    if (index < dims[0]) {
      hsize_t start[3] = {index, 0, 0};
      hsize_t count[3] = {1, hsize_t(snap.cellsCircumferential), hsize_t(snap.cellsAxial)};
      H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr);
      Handle mspace(H5Screate_simple(3, count, nullptr));
      snap.gap.assign(cells, 0.0);
      checkStatus(H5Dread(ds, H5T_NATIVE_DOUBLE, mspace, fspace, H5P_DEFAULT, snap.gap.data()), "H5Dread", "h_m");
    }
  }
  return snap;
}

CheckpointRead readCheckpointUnchecked(const std::string& path) {
  QuietHdf5 quiet;
  Handle file = openForRead(path);
  CheckpointRead out;
  int best = -1, bestSeq = -1;
  for (int slot = 0; slot < 2; ++slot) {
    const SlotState st = slotState(file, slot);
    if (st.valid && st.sequence > bestSeq) best = slot, bestSeq = st.sequence;
  }
  if (best < 0) return out;
  Handle g(check(H5Gopen2(file, kCheckpointSlots[best], H5P_DEFAULT), "H5Gopen", kCheckpointSlots[best]));
  out.found = true;
  out.checkpoint.time = readDoubleAttr(g, "time_s", path);
  out.checkpoint.names = readStringDataset(g, "names", path);
  for (const auto& name : out.checkpoint.names)
    out.checkpoint.values.push_back(readAll<double>(g, name.c_str(), H5T_NATIVE_DOUBLE, path));
  return out;
}

// What a reader of a damaged file throws (an HDF5 call failing, an attribute asking for an
// absurd allocation) becomes one InputError naming the file; InputErrors pass through.
template <class Read>
auto readingDamaged(const std::string& path, Read read) {
  try {
    return read();
  } catch (const InputError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: damaged run file (its sizes ask for more memory than there is)", path));
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: damaged run file ({})", path, e.what()));
  }
}

}  // namespace

RunData readRunFile(const std::string& path) {
  return readingDamaged(path, [&] { return readRunFileUnchecked(path); });
}

FieldSnapshot readFieldSnapshot(const std::string& path, int film, std::size_t index) {
  return readingDamaged(path, [&] { return readFieldSnapshotUnchecked(path, film, index); });
}

CheckpointRead readCheckpoint(const std::string& path) {
  return readingDamaged(path, [&] { return readCheckpointUnchecked(path); });
}

}  // namespace rotorsim
