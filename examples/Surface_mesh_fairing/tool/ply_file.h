// Copyright (c) 2026 Surface_mesh_fairing developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A PLY file kept as it came: its header and the bytes of every element,
// of which only x, y, z and the faces' vertex indices are parsed. The
// output (ply_writer.h) has the input's header, encoding, property types
// and values; only the positions (and stored normals, recomputed) change.

#ifndef SMF_CLI_PLY_FILE_H
#define SMF_CLI_PLY_FILE_H

#include "file_bytes.h"
#include "mesh_file.h"
#include "ply_records.h"
#include "ply_writer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace smf_cli {

class Ply_file : public Mesh_file
{
public:
  /// Reads the file `path`, whose content is `bytes`, into `soup`.
  Ply_file(const std::string& path, std::string bytes, Soup& soup)
    : bytes_(std::move(bytes)), size_(bytes_.size()), fingerprint_(fingerprint(bytes_)), records_(path, bytes_),
      layout_(records_)
  {
    read_points(soup.points);
    read_faces(soup);
    check_edges();
  }

  bool has_normals() const override { return layout_.normal[0] != none; }

  /// Frees the records while the mesh is faired; `write()` reads them again.
  void release() const override { std::string().swap(bytes_); }

  std::vector<File_point> input_points() const override
  {
    reload();
    std::vector<File_point> points;
    read_points(points);
    return points;
  }

  bool vertex_values(const std::string& name, std::vector<double>& values) const override
  {
    const Ply_element& v = records_.element(layout_.vertex);
    const std::size_t p = v.find(name);
    if(p == v.properties.size() || v.properties[p].is_list)
      return false;
    values.clear();
    values.reserve(std::size_t(v.count));
    std::vector<Span> spans(v.properties.size());
    std::size_t at = records_.section(layout_.vertex);
    for(std::size_t i = 0; i < v.count; ++i)
    {
      at = layout_.vertex_spans(i, at, spans);
      values.push_back(records_.value(layout_.vertex, i, v.properties[p], spans[p]));
    }
    return true;
  }

  std::string vertex_property_names() const override
  {
    std::string names;
    for(const Ply_property& p : records_.element(layout_.vertex).properties)
      names += (names.empty() ? "" : ", ") + p.name;
    return names;
  }

  Attribute_notes write(std::ostream& os, const Output_mesh& m) const override
  {
    reload();
    return Ply_writer(records_, layout_, m).write(os);
  }

private:
  static constexpr std::size_t none = Ply_records::none;

  /// Reads the records again after `release()`, if the file is still as it was.
  void reload() const
  {
    if(!bytes_.empty() || size_ == 0)
      return;
    bytes_ = read_file_bytes(records_.path(), "the input");
    if(bytes_.size() != size_ || fingerprint(bytes_) != fingerprint_)  // what was checked is what is read
      throw File_error("the input " + records_.path() + " changed while it was faired");
  }

  void read_points(std::vector<File_point>& points) const
  {
    const std::size_t e = layout_.vertex;
    const Ply_element& v = records_.element(e);
    points.reserve(std::size_t(v.count));
    std::vector<Span> spans(v.properties.size());
    std::size_t at = records_.section(e);
    double xyz[3];
    if(layout_.fixed_vertex_size && !has_normals())  // most binary files: the coordinates read in place
    {
      const Ply_binary& b = records_.binary();
      std::size_t offset[3];
      Ply_type type[3];
      for(int c = 0; c < 3; ++c)
        offset[c] = layout_.offsets[layout_.point[c]], type[c] = v.properties[layout_.point[c]].type;
      for(std::size_t i = 0; i < v.count; ++i, at += layout_.stride)
      {
        for(int c = 0; c < 3; ++c)
          xyz[c] = b.get(&bytes_[at + offset[c]], type[c]);
        if(!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
          throw records_.bad(e, i, at, "a coordinate is not a finite number");
        points.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
      return;
    }
    for(std::size_t i = 0; i < v.count; ++i)
    {
      at = layout_.vertex_spans(i, at, spans);
      for(int c = 0; c < 3; ++c)
        xyz[c] = records_.value(e, i, v.properties[layout_.point[c]], spans[layout_.point[c]]);
      for(int c = 0; c < 3 && has_normals(); ++c)  // checked, for the writer, which compares them
        records_.value(e, i, v.properties[layout_.normal[c]], spans[layout_.normal[c]]);
      points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }

  void read_faces(Soup& soup) const
  {
    const std::size_t e = layout_.face;
    const Ply_element& f = records_.element(e);
    const Ply_property& list = f.properties[layout_.indices];
    const std::size_t vertices = soup.points.size();
    // A face takes at least its count's bytes; its corners, at least their
    // bytes each: the section holds at most that many.
    const std::size_t bytes = records_.section(e + 1) - records_.section(e);
    soup.polygons.reserve(std::size_t(f.count),
                          std::min<std::size_t>(3 * std::size_t(f.count),
                                                bytes / (records_.ascii() ? 2 : size_of(list.type))));
    std::vector<Span> spans(f.properties.size());
    std::size_t at = records_.section(e);
    const Ply_records::One_list& o = records_.one_list(e);
    const bool one_list = o.list == layout_.indices;
    const Ply_binary& b = records_.binary();
    const std::size_t count_size = size_of(list.count_type), item_size = size_of(list.type);
    for(std::size_t face = 0; face < f.count; ++face)
    {
      const std::size_t begin = at;
      Ply_records::List l;
      if(one_list)  // binary faces whose only list is the indices, which Ply_records checked: read in place
      {
        l.n = std::size_t(b.get(&bytes_[at + o.before], list.count_type));
        l.at = at + o.before + count_size;
        at = l.at + l.n * item_size + o.after;
      }
      else
        at = layout_.face_list(face, at, spans, l);
      std::uint32_t* polygon = soup.polygons.add(l.n);
      for(std::size_t k = 0; k < l.n; ++k)
      {
        const double x = one_list ? b.get(&bytes_[l.at + k * item_size], list.type) : records_.item(e, face, list, l);
        if(!(x >= 0. && x < double(vertices)))
          throw records_.bad(e, face, begin, "it refers to vertex " + std::to_string(std::int64_t(x)) +
                                                 ", but the vertices are numbered from 0 to " +
                                                 std::to_string(std::int64_t(vertices) - 1));
        polygon[k] = std::uint32_t(x);
      }
    }
  }

  /// The vertices of the edges, which a repair renumbers: numbers of their type.
  void check_edges() const
  {
    const std::size_t e = layout_.edge;
    if(e == none)
      return;
    std::vector<Span> spans(records_.element(e).properties.size());
    std::size_t at = records_.section(e);
    for(std::size_t i = 0; i < records_.element(e).count; ++i)
    {
      at = records_.skip_record(e, i, at, spans.data());
      for(std::size_t p : layout_.edge_vertex)
        records_.value(e, i, records_.element(e).properties[p], spans[p]);
    }
  }

  /// A 64-bit hash of `bytes`: FNV-1a on words, in four lanes (a pass costs what reading the memory does).
  static std::uint64_t fingerprint(const std::string& bytes)
  {
    const std::uint64_t prime = 0x100000001b3ull;
    std::uint64_t h[4] = {0xcbf29ce484222325ull, 1, 2, 3}, w[4];
    std::size_t at = 0;
    for(; at + 32 <= bytes.size(); at += 32)
    {
      std::memcpy(w, bytes.data() + at, 32);
      for(int k = 0; k < 4; ++k)
        h[k] = (h[k] ^ w[k]) * prime;
    }
    for(; at < bytes.size(); ++at)
      h[0] = (h[0] ^ std::uint64_t(static_cast<unsigned char>(bytes[at]))) * prime;
    return ((h[0] * prime ^ h[1]) * prime ^ h[2]) * prime ^ h[3];
  }

  mutable std::string bytes_;  // the whole file, freed while the mesh is faired
  std::size_t size_;
  std::uint64_t fingerprint_;
  Ply_records records_;
  Ply_layout layout_;
};

} // namespace smf_cli

#endif // SMF_CLI_PLY_FILE_H
