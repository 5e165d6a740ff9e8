/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | spheroidFoam: cancer spheroids in microchannels
   \\    /   O peration     | built on OpenFOAM: The Open Source CFD Toolbox
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 spheroidFoam developers
-------------------------------------------------------------------------------
License
    This file is part of spheroidFoam.

    spheroidFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    spheroidFoam is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU
    General Public License for more details.

    You should have received a copy of the GNU General Public License
    along with spheroidFoam (LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.

Function
    Foam::spheroidFoam::getEnum

Description
    The value of a mode entry (a word from a fixed set) as its enumeration:
    the default if an optional entry is absent, a FatalIOErrorInLookup
    naming the file, the entry, the valid words and what each means if it
    holds another word.

Usage
    \verbatim
    enum class side { fluid, membrane };
    const Enum<side> sideNames({{side::fluid, "fluid"}, ...});
    const side s = getEnum(dict, "actsOn", sideNames, side::fluid,
        "fluid: a momentum sink; membrane: a force on the vertices");
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef spheroidFoamGetEnum_H
#define spheroidFoamGetEnum_H

#include "dictionary.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidFoam
{

//- names[dict.key], a required entry; meanings explains the words
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const char* meanings
)
{
    const word value(dict.get<word>(key, keyType::LITERAL));
    if (!names.found(value))
    {
        // "Unknown shape type cube" for shape { type cube; }, as OpenFOAM's
        // selectors say; "Unknown actsOn type wall" for other keys
        const word tag(key == "type" ? dict.dictName() : key);
        FatalIOErrorInLookup(dict, tag, value, names)
            << "(entry '" << key << "' in " << dict.name() << "; "
            << meanings << ")" << exit(FatalIOError);
    }
    return names[value];
}


//- names[dict.key], or deflt without the entry
template<class EnumType>
EnumType getEnum
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt,
    const char* meanings
)
{
    return
        dict.found(key, keyType::LITERAL)
      ? getEnum(dict, key, names, meanings)
      : deflt;
}

} // End namespace spheroidFoam
} // End namespace Foam

#endif

// ************************************************************************* //
