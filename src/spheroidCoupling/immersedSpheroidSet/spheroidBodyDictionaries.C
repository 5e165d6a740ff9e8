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
#include "IOdictionary.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

const Foam::wordList& Foam::spheroidBodyDictionaries::setEntries()
{
    static const wordList e({"bodies", "materials", "bodyContact"});
    return e;
}


bool Foam::spheroidBodyDictionaries::isSet(const dictionary& top)
{
    return top.found("bodies", keyType::LITERAL);
}


Foam::wordList Foam::spheroidBodyDictionaries::names(const dictionary& top)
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
    wordList n(list.size());
    wordHashSet seen;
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
        if (!seen.insert(name))
        {
            FatalIOErrorInFunction(top)
                << "Body '" << name << "' appears twice in the list 'bodies' of"
                << " dictionary " << top.name() << ": every body needs its own"
                << " name (its outputs are postProcessing/spheroid/<name>)"
                << exit(FatalIOError);
        }
        n[i] = name;
    }
    return n;
}


Foam::PtrList<Foam::dictionary> Foam::spheroidBodyDictionaries::bodies
(
    const dictionary& top
)
{
    const wordList bodyNames(names(top));
    const PtrList<entry> list
    (
        top.lookupEntry("bodies", keyType::LITERAL).stream()
    );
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
        const dictionary& own = list[i].dict();
        autoPtr<dictionary> d(new dictionary(shared));
        d->name() = top.name()/"bodies"/name;

        if (own.found("material", keyType::LITERAL))
        {
            const word m(own.get<word>("material", keyType::LITERAL));
            if (!materials.isDict(m))
            {
                FatalIOErrorInFunction(own)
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
