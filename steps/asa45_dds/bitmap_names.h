// bitmap_names.h - asa45: a *BITMAP found in another form when the named file is missing: the
// same name with another image extension (box.bmp -> box.dds), or a DOS 8.3 short name
// ("CIR_BL~1.DDS") expanded against the files beside the model.
#pragma once

#include <string>

#include "common/texture.h"

namespace ase {

// FindBitmap, then the other forms of the name; `used` says which form was found ("" for the name itself).
BitmapSearch FindBitmapAnyForm(const std::string& aseFile, const std::string& bitmapPath, std::string& used);

// The long name in `dir` that the 8.3 name `shortName` stands for ("" for none): the Nth file,
// in name order, whose name without spaces starts with the letters before "~N" and has the
// same extension.
std::string ExpandShortName(const std::string& dir, const std::string& shortName);

}  // namespace ase
