#pragma once
// The built-in importers, one factory each (each lives in its own file).

#include <memory>

#include "zmpkit/io/importer.h"

namespace zmpkit::io {

std::unique_ptr<Importer> MakeManifestImporter();
std::unique_ptr<Importer> MakeDelimitedImporter();
std::unique_ptr<Importer> MakeHrpsysSeqplayImporter();
std::unique_ptr<Importer> MakeHrpsysDataLoggerImporter();
std::unique_ptr<Importer> MakeOpenHrpLogImporter();
std::unique_ptr<Importer> MakeGrxuiCsvImporter();
std::unique_ptr<Importer> MakeC3dImporter();
std::unique_ptr<Importer> MakeEurobenchImporter();
std::unique_ptr<Importer> MakeMatImporter();

}  // namespace zmpkit::io
