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

#include "spheroidBodyDictionaries.H"
#include "spheroidCluster.H"
#include "spheroidEntryChecks.H"
#include "IOdictionary.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

const Foam::wordList& Foam::spheroidBodyDictionaries::setEntries()
{
    static const wordList e({"bodies", "materials", "bodyContact", "bodyAdhesion"});
    return e;
}


bool Foam::spheroidBodyDictionaries::isSet(const dictionary& top)
{
    return top.found("bodies", keyType::LITERAL);
}


namespace
{

using namespace Foam;

// The list's entries, a cluster expanded into its cells: names and each
// body's own entries
void expand
(
    const dictionary& top,
    wordList& names,
    PtrList<dictionary>& own
)
{
    const entry& e = top.lookupEntry("bodies", keyType::LITERAL);
    const bool isList =
        !e.isDict() && e.stream().size()
     && e.stream()[0].isPunctuation()
     && e.stream()[0].pToken() == token::BEGIN_LIST;
    if (!isList)
    {
        FatalIOErrorInFunction(top)
            << "Entry 'bodies' of dictionary " << top.name() << " must be a"
            << " list of named bodies, bodies ( <name> { centre (x y z); ... }"
            << " ... );" << exit(FatalIOError);
    }
    const PtrList<entry> list(e.stream());
    if (list.empty())
    {
        FatalIOErrorInFunction(top)
            << "Entry 'bodies' of dictionary " << top.name() << " is an empty"
            << " list: give at least one body, or remove it for the one"
            << " spheroid" << exit(FatalIOError);
    }

    DynamicList<word> n;
    DynamicList<dictionary*> d;
    forAll(list, i)
    {
        const word& name = list[i].keyword();
        if (!list[i].isDict())
        {
            FatalIOErrorInFunction(top)
                << "Body '" << name << "' of the list 'bodies' in dictionary "
                << top.name() << " is not a dictionary: expected " << name
                << " { centre (x y z); ... }" << exit(FatalIOError);
        }
        dictionary b(list[i].dict());
        b.name() = top.name()/"bodies"/name;
        if (!b.found("type", keyType::LITERAL))
        {
            n.append(name);
            d.append(new dictionary(b));
            continue;
        }
        const word type(b.get<word>("type", keyType::LITERAL));
        if (type != "cluster")
        {
            FatalIOErrorInFunction(b)
                << "Entry 'type' = " << type << " of body '" << name << "' in"
                << " dictionary " << top.name() << ": the only type is"
                << " cluster (cells packed about a centre); a single body"
                << " has no type" << exit(FatalIOError);
        }
        using namespace spheroidFoam;
        const label cells = getLabelOrDefault(b, "cells", 0, 1);
        if (cells > 100)
        {
            FatalIOErrorInFunction(b)
                << "Entry 'cells' = " << cells << " of cluster '" << name
                << "' in dictionary " << top.name() << ": expected 1 to 100"
                << exit(FatalIOError);
        }
        const scalar dc = getInRange(b, "cellDiameter", 0, 1e-2, true, false, "m");
        const scalar gap = getInRangeOrDefault(b, "gap", 0, 0, 1e-3, false, false, "m");
        if (!b.found("centre", keyType::LITERAL))
        {
            FatalIOErrorInFunction(b)
                << "Entry 'centre' (x y z) [m] of cluster '" << name << "' not"
                << " found in dictionary " << top.name() << exit(FatalIOError);
        }
        const vector c(b.get<vector>("centre", keyType::LITERAL));
        const label seed0 = b.getOrDefault<label>("seed", 1, keyType::LITERAL);
        const List<vector> x(spheroidCluster::centres(cells, dc, gap, c));
        forAll(x, k)
        {
            dictionary* cell = new dictionary(b);
            for (const word& w : {"type", "cells", "cellDiameter", "gap"})
            {
                cell->remove(w);
            }
            cell->set("diameter", dc);
            cell->set("centre", x[k]);
            cell->set("seed", seed0 + k);
            n.append(name + Foam::name(k));
            d.append(cell);
        }
    }

    names.transfer(n);
    own.setSize(d.size());
    forAll(d, i)
    {
        own.set(i, d[i]);
    }

    wordHashSet seen;
    for (const word& name : names)
    {
        if (!seen.insert(name))
        {
            FatalIOErrorInFunction(top)
                << "Body '" << name << "' appears twice in the list 'bodies' of"
                << " dictionary " << top.name() << ": every body needs its own"
                << " name (its outputs are postProcessing/spheroid/<name>; a"
                << " cluster's cells are <name>0, <name>1, ...)"
                << exit(FatalIOError);
        }
    }
}

} // End anonymous namespace


Foam::wordList Foam::spheroidBodyDictionaries::names(const dictionary& top)
{
    wordList n;
    PtrList<dictionary> own;
    expand(top, n, own);
    return n;
}


Foam::PtrList<Foam::dictionary> Foam::spheroidBodyDictionaries::bodies
(
    const dictionary& top
)
{
    wordList bodyNames;
    PtrList<dictionary> list;
    expand(top, bodyNames, list);
    const dictionary& materials = top.subOrEmptyDict("materials");

    // The shared entries
    dictionary shared(top);
    for (const word& k : setEntries())
    {
        shared.remove(k);
    }

    PtrList<dictionary> out(list.size());
    forAll(list, i)
    {
        const word& name = bodyNames[i];
        const dictionary& own = list[i];
        autoPtr<dictionary> d(new dictionary(shared));
        d->name() = top.name()/"bodies"/name;

        if (own.found("material", keyType::LITERAL))
        {
            const word m(own.get<word>("material", keyType::LITERAL));
            if (!materials.isDict(m))
            {
                FatalIOErrorInFunction(top)
                    << "Entry 'material' = " << m << " of body '" << name
                    << "' in dictionary " << top.name() << ": no material of"
                    << " that name in 'materials' (its materials: "
                    << materials.toc() << ")" << exit(FatalIOError);
            }
            d->merge(materials.subDict(m));
        }
        dictionary ownEntries(own);
        ownEntries.remove("material");
        d->merge(ownEntries);
        out.set(i, d.ptr());
    }
    return out;
}


Foam::wordList Foam::spheroidBodyDictionaries::caseBodies(const Time& runTime)
{
    IOobject io
    (
        "spheroidProperties", runTime.constant(), runTime,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        return wordList();
    }
    const IOdictionary top(io);
    return isSet(top) ? names(top) : wordList();
}


// ************************************************************************* //
