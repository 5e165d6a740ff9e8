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

#include "spheroidState.H"

#include "IOdictionary.H"
#include "vectorIOField.H"
#include "OSspecific.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::spheroidState::dirName("spheroid");

const Foam::word Foam::spheroidState::markerName("complete");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

IOobject stateIO
(
    const Time& runTime,
    const word& name,
    const word& timeName,
    const IOobject::readOption r,
    const word& body
)
{
    return IOobject
    (
        name,
        timeName,
        spheroidState::bodyDir(body),
        runTime,
        r,
        IOobject::NO_WRITE,
        false           // not registered: read or written once, here
    );
}


void writePoints
(
    const Time& runTime,
    const word& name,
    const dpd::Points& p,
    const string& note,
    const word& body
)
{
    vectorIOField field
    (
        stateIO(runTime, name, runTime.timeName(), IOobject::NO_READ, body),
        label(p.cols())
    );
    field.note() = note;
    forAll(field, i)
    {
        field[i] = vector(p(0, i), p(1, i), p(2, i));
    }
    field.regIOobject::write();
}


dpd::Points readPoints
(
    const Time& runTime,
    const word& name,
    const word& timeName,
    const word& body
)
{
    const vectorIOField field
    (
        stateIO(runTime, name, timeName, IOobject::MUST_READ, body)
    );
    dpd::Points p(3, field.size());
    forAll(field, i)
    {
        p(0, i) = field[i].x();
        p(1, i) = field[i].y();
        p(2, i) = field[i].z();
    }
    return p;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::fileName Foam::spheroidState::bodyDir(const word& body)
{
    return body.empty() ? fileName(dirName) : fileName(dirName/body);
}


bool Foam::spheroidState::found
(
    const Time& runTime,
    const word& timeName,
    const word& body
)
{
    const fileName dir(runTime.path()/timeName);
    return isFile(dir/bodyDir(body)/"state") && isFile(dir/dirName/markerName);
}


void Foam::spheroidState::markComplete(const Time& runTime)
{
    const fileName dir(runTime.path()/runTime.timeName()/dirName);
    const fileName tmp(dir/markerName + ".tmp");
    {
        OFstream os(tmp);
        os  << "// " << runTime.timeName() << " s: the fluid fields and the"
            << " spheroid files of this time are complete" << nl
            << "time " << runTime.timeName() << ';' << endl;
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << tmp << exit(FatalError);
        }
    }
    if (!Foam::mv(tmp, dir/markerName))
    {
        FatalErrorInFunction
            << "Cannot rename " << tmp << " to " << dir/markerName
            << exit(FatalError);
    }
}


bool Foam::spheroidState::continues
(
    const Time& runTime,
    const wordList& extraFiles,
    const wordList& bodies
)
{
    // Each body's files, then the marker (bodyDir/file)
    wordList perBody({"positions", "velocities", "forces", "state"});
    perBody.append(extraFiles);
    List<fileName> files;
    for (const word& b : (bodies.empty() ? wordList(1) : bodies))
    {
        for (const word& f : perBody)
        {
            files.append(b.empty() ? fileName(f) : fileName(b/f));
        }
    }
    files.append(markerName);

    // The files of a state missing in time directory t of this processor
    const auto missing = [&](const word& t)
    {
        List<fileName> m;
        for (const fileName& f : files)
        {
            if (!isFile(runTime.path()/t/dirName/f))
            {
                m.append(f);
            }
        }
        return m;
    };

    const word start = runTime.timeName();
    const List<fileName> here(missing(start));
    if (returnReduce(here.empty(), andOp<bool>()))
    {
        return true;
    }

    // The master's times, latest first: the last complete one and whether
    // the case has a spheroid's history at other times (files at the start
    // time alone are a first write cut short: a fresh start replaces them)
    instantList times(runTime.times());
    Pstream::scatter(times);
    word last;
    bool history = false;
    forAllReverse(times, i)
    {
        const word& t = times[i].name();
        if (t == start || t == "constant")
        {
            continue;
        }
        const bool complete = returnReduce(missing(t).empty(), andOp<bool>());
        history =
            history
         || complete
         || returnReduce(isDir(runTime.path()/t/dirName), orOp<bool>());
        if (complete && last.empty() && times[i].value() < runTime.value())
        {
            last = t;
        }
    }
    // A serial run of a reconstructed parallel case: reconstructPar does
    // not carry the spheroid's files, which stay in processor*/<time>/
    const fileName inProcessor(runTime.path()/"processor0"/start/dirName);
    if (!history && !Pstream::parRun() && start != "0" && isDir(inProcessor))
    {
        FatalErrorInFunction
            << "The start time " << start << " s has the fluid's fields but"
            << " no spheroid state in " << runTime.path()/start << "; the"
            << " state of that time is in " << inProcessor << ", written by a"
            << " parallel run (reconstructPar does not carry it)." << nl
            << "Continue in parallel (decomposed as before), or copy the"
            << " state of processor0 (it holds every body's) to the case:"
            << nl << "    cp -r " << inProcessor << ' '
            << runTime.path()/start << '/' << nl
            << "(A serial run would otherwise start the spheroid afresh at"
            << " this time.) Nothing is written." << exit(FatalError);
    }
    if (!history)
    {
        if (returnReduce(isDir(runTime.path()/start/dirName), orOp<bool>()))
        {
            Info<< "The spheroid files in " << start << "/" << dirName
                << " are a first write cut short (no other time has a"
                << " spheroid): a fresh spheroid replaces them" << nl;
        }
        return false;
    }

    // Which processors lack what (gathered to the master for the message)
    List<List<fileName>> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = here;
    Pstream::gatherList(all);
    OStringStream what;
    forAll(all, proci)
    {
        if (all[proci].size())
        {
            what<< nl << "    ";
            if (Pstream::parRun())
            {
                what<< "processor" << proci << ": ";
            }
            what<< runTime.path()/start/dirName << ": missing";
            for (const fileName& f : all[proci])
            {
                what<< ' ' << f.c_str();
            }
        }
    }
    FatalErrorInFunction
        << "The start time " << start << " s holds no complete spheroid state,"
        << " though the case has a spheroid's history (a write cut short?):"
        << what.str().c_str() << nl
        << (last.empty() ? "No earlier time has a complete state." : "")
        << (last.empty() ? "" : "The last time with a complete state is ")
        << (last.empty() ? word::null : last)
        << (last.empty() ? "" : " s: set startFrom startTime; startTime <that time>;"
            " in system/controlDict, or remove the later time directories.")
        << nl << "(The marker '" << markerName << "' is written after all of a"
        << " time's files, fluid and spheroid; a time without it was cut"
        << " short.)" << nl << "Nothing is written." << exit(FatalError);
    return false;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidState::write
(
    const Time& runTime,
    const dpd::UnitScaling& units,
    const word& body
) const
{
    // 17 significant digits round-trip a double; restored afterwards
    const unsigned int oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(oldPrecision, 17u));

    mkDir(runTime.path()/runTime.timeName()/bodyDir(body));

    OStringStream unitNote;
    unitNote
        << "model units: length " << units.length() << " m, velocity "
        << units.velocityToSI(1) << " m/s, force " << units.force() << " N";

    writePoints(runTime, "positions", x, "positions, " + unitNote.str(), body);
    writePoints(runTime, "velocities", v, "velocities, " + unitNote.str(), body);
    writePoints(runTime, "forces", f, "forces, " + unitNote.str(), body);

    IOdictionary dict
    (
        stateIO(runTime, "state", runTime.timeName(), IOobject::NO_READ, body)
    );
    dict.note() = "state of the DPD spheroid (dpdSpheroidFoam)";
    dict.add("step", label(step));
    dict.add("seed", label(seed));
    dict.add("prestress", prestress);
    dict.add("time", time);
    dict.add("deltaT", deltaT);
    dict.add("numShell", numShell);
    dict.add("numCore", numCore);
    dict.add("lengthUnit", units.length());
    dict.add("velocityUnit", units.velocityToSI(1));
    dict.add("forceUnit", units.force());
    dict.add("timeUnit", units.time());
    dict.add("referenceSegments", referenceSegments);
    dict.add("referenceChords", referenceChords);
    dict.add("referencePerimeter", referencePerimeter);
    dict.regIOobject::write();

    IOstream::defaultPrecision(oldPrecision);
}


void Foam::spheroidState::read
(
    const Time& runTime,
    const word& timeName,
    const word& body
)
{
    const IOdictionary dict
    (
        stateIO(runTime, "state", timeName, IOobject::MUST_READ, body)
    );

    step = std::uint64_t(dict.get<label>("step"));
    seed = std::uint64_t(dict.get<label>("seed"));
    prestress = dict.getOrDefault<scalar>("prestress", 0);
    time = dict.get<scalar>("time");
    deltaT = dict.get<scalar>("deltaT");
    numShell = dict.get<label>("numShell");
    numCore = dict.get<label>("numCore");
    referenceSegments = dict.get<scalarList>("referenceSegments");
    referenceChords = dict.get<scalarList>("referenceChords");
    referencePerimeter = dict.get<scalar>("referencePerimeter");

    x = readPoints(runTime, "positions", timeName, body);
    v = readPoints(runTime, "velocities", timeName, body);
    f = readPoints(runTime, "forces", timeName, body);

    const label n = numShell + numCore;
    if (x.cols() != n || v.cols() != n || f.cols() != n)
    {
        FatalIOErrorInFunction(dict)
            << "The state in " << dict.path() << " holds " << x.cols()
            << " positions, " << v.cols() << " velocities and " << f.cols()
            << " forces, expected numShell + numCore = " << n
            << exit(FatalIOError);
    }
}


void Foam::spheroidState::checkPrestress
(
    const dictionary& dict,
    const scalar alpha,
    const fileName& stateDir
) const
{
    // Exact: the state holds 17 digits, which read back to the same double
    if (alpha != prestress)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'prestress' = " << alpha << " in dictionary "
            << dict.name() << " differs from the prestress " << prestress
            << " of the state in " << stateDir << ": its shell was stressed"
            << " against another reference shape, and the continued run"
            << " would not be the one that was started. Use prestress "
            << prestress << ", or start a new run"
            << exit(FatalIOError);
    }
}


// ************************************************************************* //
