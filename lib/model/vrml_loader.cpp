// OpenHRP VRML97 robot models. The work is split by stage under model/vrml/: lexer (tokens),
// parser (the generic VRML97 scene graph), document_loader (files and Inlines), builder (OpenHRP's
// PROTOs to a RobotModel, with shapes.cpp and feet.cpp). This file only ties them together.
#include "zmpkit/model/loader.h"

#include "model/vrml/builder.h"
#include "model/vrml/document_loader.h"

namespace zmpkit {

std::optional<RobotModel> LoadVrmlModel(const std::filesystem::path& path,
                                        const ModelLoadOptions& options, DiagnosticSink& sink) {
  vrml::DocumentLoader loader(sink);
  const vrml::Document* document = loader.Load(path, path.string());
  if (!document) return std::nullopt;
  return vrml::BuildRobotModel(loader, *document, options, sink);
}

}  // namespace zmpkit
