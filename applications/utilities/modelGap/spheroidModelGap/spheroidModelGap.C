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

Application
    spheroidModelGap

Group
    grpSpheroidFoamUtilities

Description
    The discrepancy workflow of issue 7 on a dpdSpheroidFoam case: given
    measured camera data, it aligns model and data in time, locates the
    disagreement per phase and outline point against the noise, recalibrates
    the model's existing parameters, fits every candidate effect of the
    catalogue (concurrently), names the missing one by BIC and shows the gap
    before and after (src/modelGap/workflow.h for the method and its
    thresholds).

    The model is the case's constant/spheroidProperties (shape type sphere,
    load type compression) under the load schedule of system/modelGapDict,
    evaluated IN PROCESS by src/modelGap (one dpd::SpheroidModel per
    evaluation, no files): an NLopt fit needs tens of runs per candidate.

    Output (only after every input was read and checked, so bad input
    leaves the case as it was): \<case\>/modelGap/report.md with PNG plots
    and the data behind them, and the updated dictionaries of the named
    effects: modelGap/constant/spheroidProperties (the case's with the
    recalibrated and named entries changed) and modelGap/namedEffects (the
    fitted values of every named effect, including those the compression
    application has no entry for yet: prestress, wallFriction, adhesion).
    With -apply, constant/spheroidProperties itself is replaced (the old one
    kept as spheroidProperties.orig).

Usage
    \b spheroidModelGap [-apply] [-dict system/modelGapDict] [-noFlowRuns]

    system/modelGapDict:
    \table
        Property     | Description                              | Required | Default
        data         | measured data file (dataTable.h, spheroidDat.h) | yes |
        observables  | columns to compare                       | no  | all the model has
        calibrate    | existing entries to recalibrate          | no  | (shearModulus)
        schedule     | { loadStart loadEnd releaseStart releaseEnd endTime } [s] | yes |
        sampleInterval | model output interval [s]              | no  | 0.002
        bicThreshold | dBIC to name an effect                   | no  | 10
        rounds       | effects to look for one after another    | no  | 1
        threads      | concurrent candidate fits                | no  | 2
        maxOffset    | clock-offset bracket [s]                 | no  | 0.01
        maxEvaluations | NLopt runs per fit                     | no  | 30
        modelErrorVertices | fine shell: the correction and the final fit (0: off) | no | 0
        fineEvaluations | runs of the fine shell per fit       | no  | 12
        intervals    | profile-likelihood interval of a named effect's strength | no | true
        confidence   | its confidence level, in (0, 1)          | no  | 0.95
        proposeMeasurement | whenAmbiguous or always: the experiment that separates the two best | no | whenAmbiguous
        widenBounds  | continue a fit that lies on an effect's upper bound beyond it (to twice the bound, once) | no | true
        catalogue    | sub-dictionary of effects (readModelGapDict.H) | yes |
        phases       | { column thresholds names } phases from a position column of the data | no | from the schedule
    \endtable

    Data: a table whose header names every column and its unit
    (dataTable.h), or a spheroid.dat as the solvers write it or as
    spheroidImageStrain measures it from camera frames (spheroidDat.h; the
    columns an image cannot give, written as nan, are left out).

    Phases: by default those of the load schedule (approach, loading, hold,
    release, recovery). For data of a passage through a constriction, from
    the data's own position column instead (gapAnalysis.h,
    phasesFromPosition: phase k from the first frame at or past
    threshold k-1), e.g.
    \verbatim
    phases
    {
        column      centroidZ;                      // a data column
        thresholds  (1.257e-3 1.607e-3 2.193e-3);   // [m], increasing
        names       (approach entry inside exit);   // one more than thresholds
    }
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "OFstream.H"
#include "IOdictionary.H"

#include "checkEntries.H"
#include "spheroidProperties.H"

#include "dataTable.h"
#include "spheroidDat.h"
#include "report.h"
#include "workflow.h"
#include "shellHooks.h"
#include "plausibility.h"

#include <filesystem>

#include "readModelGapDict.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Find where the compression model and measured data disagree,"
        " name the missing effect, add it and show the gap shrink."
    );
    argList::noParallel();
    argList::addBoolOption("apply", "replace constant/spheroidProperties");
    argList::addOption("dict", "file", "alternative to system/modelGapDict");
    argList::addBoolOption
    (
        "noFlowRuns",
        "read the fluidForces cases' existing results, do not run their commands"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    // The model of the case
    spheroidProperties props(runTime);
    const dictionary& shapeDict = props.dict().subDict("shape");
    if (shapeDict.get<word>("type") != "sphere")
    {
        FatalIOErrorInFunction(shapeDict)
            << "spheroidModelGap rebuilds the shell for every run and needs"
            << " shape { type sphere; } in " << props.dict().name()
            << exit(FatalIOError);
    }
    const dictionary& loadDict = props.loadDict();
    if (loadDict.get<word>("type") != "compression")
    {
        FatalIOErrorInFunction(loadDict)
            << "spheroidModelGap models the compression experiment: load"
            << " type must be compression in " << props.dict().name()
            << exit(FatalIOError);
    }

    modelGap::CompressionSetup setup;
    setup.physical = props.parameters();
    setup.options = props.options();
    setup.camera = props.camera();
    setup.numPoints = props.numPoints();
    setup.force = loadDict.get<scalar>("force");
    setup.contactFraction = loadDict.getOrDefault<scalar>("contactFraction", 0.05);

    // system/modelGapDict
    const fileName dictFile =
        args.getOrDefault<fileName>("dict", runTime.system()/"modelGapDict");
    IOdictionary gapDict
    (
        IOobject
        (
            dictFile.name(), dictFile.path().name(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    spheroidFoam::checkEntries
    (
        gapDict,
        wordList
        ({
            "data", "observables", "calibrate", "schedule", "sampleInterval",
            "bicThreshold", "rounds", "threads", "maxOffset",
            "maxEvaluations", "modelErrorVertices", "fineEvaluations",
            "intervals", "confidence", "proposeMeasurement", "widenBounds",
            "catalogue", "phases"
        })
    );
    const dictionary& sch = gapDict.subDict("schedule");
    spheroidFoam::checkEntries
    (
        sch,
        wordList({"loadStart", "loadEnd", "releaseStart", "releaseEnd", "endTime"})
    );
    setup.schedule.loadStart = sch.get<scalar>("loadStart");
    setup.schedule.loadEnd = sch.get<scalar>("loadEnd");
    setup.schedule.releaseStart = sch.get<scalar>("releaseStart");
    setup.schedule.releaseEnd = sch.get<scalar>("releaseEnd");
    setup.schedule.endTime = sch.get<scalar>("endTime");
    try
    {
        setup.schedule.validate();
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(sch) << err.what() << exit(FatalIOError);
    }
    setup.sampleInterval = gapDict.getOrDefault<scalar>("sampleInterval", 0.002);

    modelGap::WorkflowOptions opt;
    modelGap::useShellHooks(opt);   // the flow case's command, gnuplot
    for (const word& w : gapDict.getOrDefault<wordList>("calibrate", wordList({"shearModulus"})))
    {
        try
        {
            opt.calibration.push_back(modelGap::makeCalibration(w));
        }
        catch (const std::invalid_argument& err)
        {
            FatalIOErrorInFunction(gapDict)
                << "Entry 'calibrate': " << err.what() << exit(FatalIOError);
        }
    }
    const dictionary& cat = gapDict.subDict("catalogue");
    for (const entry& e : cat)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(cat)
                << "Entry '" << e.keyword() << "' of catalogue in "
                << cat.name() << " is not an effect sub-dictionary"
                << exit(FatalIOError);
        }
        opt.catalogue.push_back(readEffect(e.dict()));
        // A flow case relative to this case, as the other paths are
        std::string& caseDir = opt.catalogue.back().caseDir;
        if (!caseDir.empty() && !fileName(caseDir).isAbsolute())
        {
            caseDir = runTime.path()/caseDir;
        }
        if (args.found("noFlowRuns")) opt.catalogue.back().command.clear();
    }
    opt.bicThreshold = gapDict.getOrDefault<scalar>("bicThreshold", 10);
    opt.maxEffects = gapDict.getOrDefault<label>("rounds", 1);
    opt.threads = gapDict.getOrDefault<label>("threads", 2);
    opt.fit.maxOffset = gapDict.getOrDefault<scalar>("maxOffset", 0.01);
    opt.fit.maxEvaluations = gapDict.getOrDefault<label>("maxEvaluations", 30);
    opt.modelErrorVertices = gapDict.getOrDefault<label>("modelErrorVertices", 0);
    opt.fineEvaluations = gapDict.getOrDefault<label>("fineEvaluations", 12);
    opt.intervals = gapDict.getOrDefault<bool>("intervals", true);
    opt.widenBounds = gapDict.getOrDefault<bool>("widenBounds", true);
    {
        const scalar p = gapDict.getOrDefault<scalar>("confidence", 0.95);
        if (!(p > 0 && p < 1))
        {
            FatalIOErrorInFunction(gapDict)
                << "Entry 'confidence' must lie strictly between 0 and 1, got "
                << p << exit(FatalIOError);
        }
        opt.profile.quantile = modelGap::chiSquareQuantile(p);
    }
    {
        const word w = gapDict.getOrDefault<word>("proposeMeasurement", "whenAmbiguous");
        if (w != "whenAmbiguous" && w != "always")
        {
            FatalIOErrorInFunction(gapDict)
                << "Entry 'proposeMeasurement': expected whenAmbiguous or always, got "
                << w << exit(FatalIOError);
        }
        opt.designAlways = w == "always";
    }
    if (opt.modelErrorVertices < 0 || opt.fineEvaluations < 0)
    {
        FatalIOErrorInFunction(gapDict)
            << "Entries 'modelErrorVertices' and 'fineEvaluations' must be >= 0, got "
            << opt.modelErrorVertices << " and " << opt.fineEvaluations
            << exit(FatalIOError);
    }

    // The data
    fileName dataFile = gapDict.get<fileName>("data").expand();
    if (!dataFile.isAbsolute()) dataFile = runTime.path()/dataFile;
    modelGap::Observations obs;
    try
    {
        const modelGap::DataTable t = modelGap::readMeasuredData(dataFile);
        std::vector<std::string> names;
        for (const word& w : gapDict.getOrDefault<wordList>("observables", wordList()))
        {
            names.push_back(w);
        }
        obs = modelGap::selectObservations
        (
            t, names, modelGap::compressionColumns(setup.numPoints)
        );
        for (const std::string& w : modelGap::checkPlausible(obs, setup))
        {
            WarningInFunction << w.c_str() << nl << endl;
        }
        #include "readPhases.H"
    }
    catch (const modelGap::DataError& err)
    {
        FatalErrorInFunction
            << "Bad data file (entry 'data' of " << gapDict.name() << "): "
            << err.what() << exit(FatalError);
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(gapDict)
            << "Entry 'observables' / 'data': " << err.what() << exit(FatalIOError);
    }
    Info<< "Data " << dataFile << ": " << obs.time.size() << " frames, "
        << obs.names.size() << " observables" << nl << endl;

    // The workflow
    modelGap::WorkflowResult result;
    try
    {
        result = modelGap::runWorkflow(obs, setup, opt);
    }
    catch (const std::exception& err)
    {
        FatalErrorInFunction << err.what() << exit(FatalError);
    }

    // Output
    const fileName outDir = runTime.path()/"modelGap";
    modelGap::writeReport(outDir, result.observations, result, opt);

    // Updated dictionaries of the named effects
    dictionary updated(props.dict());
    OFstream named(outDir/"namedEffects");
    named << "// spheroidModelGap: fitted values of the named effects\n";
    for (const modelGap::RoundResult& r : result.rounds)
    {
        if (r.named < 0) continue;
        const modelGap::CandidateResult& c = r.ranking[r.named];
        const std::vector<double>& v = c.fit.values;
        named << c.effect.name.c_str() << " { type " << c.effect.type.c_str() << ";";
        for (size_t k = 0; k < c.parameters.size() && k < v.size(); ++k)
        {
            named << " " << c.parameters[k].name.c_str() << " " << v[k] << ";";
        }
        named << " }\n";
        // Recalibrated entries and the named factors
        for (size_t k = 0; k < c.parameters.size() && k < v.size(); ++k)
        {
            const std::string& n = c.parameters[k].name;
            auto scale = [&](const word& key)
            {
                updated.set(key, updated.get<scalar>(key)*v[k]);
            };
            if (n == "calibration.shearModulus" && updated.found("shearModulus")) scale("shearModulus");
            else if (n == "calibration.shearModulus") scale("youngModulus");
            else if (n == "calibration.membraneViscosity" || n == "membraneViscosity.factor") scale("membraneViscosity");
            else if (n == "calibration.bendingRigidity" || n == "bendingRigidity.factor") scale("bendingRigidity");
            else if (n == "calibration.kv" || n == "coreCompressibility.kvFactor") scale("kv");
            else if (n == "interiorViscosity.factor")
            {
                dictionary& core = updated.subDictOrAdd("core");
                core.set("gammaModel", core.getOrDefault<scalar>("gammaModel", 20)*v[k]);
            }
        }
    }
    std::filesystem::create_directories(std::string(outDir/"constant"));
    {
        OFstream os(outDir/"constant"/"spheroidProperties");
        IOobject::writeBanner(os);
        os  << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            << "    class       dictionary;\n    location    \"constant\";\n"
            << "    object      spheroidProperties;\n}\n"
            << "// spheroidModelGap: the case's dictionary with the recalibrated"
            << " and named entries updated (see ../report.md, ../namedEffects)\n\n";
        updated.writeEntries(os);
    }
    if (args.found("apply") && !result.named.empty())
    {
        const fileName orig = runTime.constant()/"spheroidProperties";
        Foam::cp(runTime.path()/orig, runTime.path()/orig + ".orig");
        Foam::cp(outDir/"constant"/"spheroidProperties", runTime.path()/orig);
        Info<< "Replaced " << orig << " (old one: " << orig << ".orig)" << nl;
    }

    Info<< nl << modelGap::summary(result).c_str() << nl
        << "Report: " << outDir/"report.md" << nl << endl;
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;
    return 0;
}


// ************************************************************************* //
