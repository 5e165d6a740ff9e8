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
\*---------------------------------------------------------------------------*/

#include "pstreamWorkShare.H"
#include "UPstream.H"

#include <memory>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

dpd::WorkShare Foam::pstreamWorkShare()
{
    dpd::WorkShare share;
    if (!UPstream::parRun())
    {
        return share;
    }
    share.rank = UPstream::myProcNo();
    share.numRanks = UPstream::nProcs();

    // Byte counts and offsets of MPI_Alltoallv, kept between calls
    struct Layout
    {
        List<int> sendSizes, sendOffsets, recvSizes, recvOffsets;
    };
    const label np = share.numRanks;
    const label me = share.rank;
    auto layout = std::make_shared<Layout>();
    layout->sendSizes.setSize(np);
    layout->sendOffsets.setSize(np, 0);
    layout->recvSizes.setSize(np);
    layout->recvOffsets.setSize(np);

    share.allGather =
        [layout, np, me](const double* send, const int* counts, double* recv)
        {
            Layout& l = *layout;
            const int b = sizeof(double);
            int offset = 0;
            for (label p = 0; p < np; ++p)
            {
                l.sendSizes[p] = b*counts[me];
                l.recvSizes[p] = b*counts[p];
                l.recvOffsets[p] = offset;
                offset += b*counts[p];
            }
            UPstream::allToAll
            (
                reinterpret_cast<const char*>(send),
                l.sendSizes,
                l.sendOffsets,
                reinterpret_cast<char*>(recv),
                l.recvSizes,
                l.recvOffsets
            );
        };
    return share;
}


// ************************************************************************* //
