// The final-state files of a run (docs/OUTPUTS.md lists every column and
// its unit): contacts.csv, rdf.csv, coordination.csv, forces.csv.
#pragma once

#include <filesystem>
#include <vector>

#include "analysis/coordination.hpp"
#include "analysis/force_distribution.hpp"
#include "analysis/rdf.hpp"
#include "files/atomic_file.hpp"
#include "state/pair_record.hpp"
#include "state/particles.hpp"

namespace finepack {

// contacts.csv, one row per pair record as they come (never all held).
class ContactsCsvWriter {
 public:
  ContactsCsvWriter(const std::filesystem::path& file, const Particles& particles);
  void write(const PairRecord& record);
  // Without it (an exception on the way) the file is not created.
  void commit() { out_.commit(); }

 private:
  const Particles& particles_;
  AtomicFileWriter out_;
};
void write_rdf_csv(const std::filesystem::path& file, const Rdf& rdf);
void write_coordination_csv(const std::filesystem::path& file, const CoordinationHistogram& h);
void write_forces_csv(const std::filesystem::path& file, const ForceDistributions& f);

}  // namespace finepack
