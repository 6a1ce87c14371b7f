// The opening every snapshot file of the run shares: a VTK PolyData file (ASCII, ParaView's
// XML format) whose field data starts with the physical time, as ParaView reads it.
#pragma once

#include <iomanip>
#include <ostream>

namespace scene {

// writes up to and with the TIME array; the caller adds more field data or closes it
inline void write_vtp_opening(std::ostream& out, double time_s) {
  out << std::setprecision(9);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "<PolyData>\n<FieldData>\n"
         "<DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">"
      << time_s << "</DataArray>\n";
}

}  // namespace scene
