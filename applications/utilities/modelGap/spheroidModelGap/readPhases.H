// The optional phases sub-dictionary of modelGapDict: the passage's phases
// from a position column of the data table t (in its clock), into
// opt.phases; FatalIOError naming the entry on a missing column or bad
// thresholds.
if (gapDict.found("phases"))
{
    const dictionary& ph = gapDict.subDict("phases");
    spheroidFoam::checkEntries(ph, wordList({"column", "thresholds", "names"}));
    const word column(ph.get<word>("column"));
    if (!t.has(column))
    {
        FatalIOErrorInFunction(ph)
            << "Entry 'column' of " << ph.name() << ": the data file "
            << dataFile << " has no column '" << column << "'"
            << exit(FatalIOError);
    }
    const List<scalar> thresholds(ph.get<List<scalar>>("thresholds"));
    const wordList phaseNames(ph.get<wordList>("names"));
    try
    {
        opt.phases = modelGap::phasesFromPosition
        (
            t.time(), t.column(column),
            std::vector<double>(thresholds.begin(), thresholds.end()),
            std::vector<std::string>(phaseNames.begin(), phaseNames.end())
        );
    }
    catch (const std::invalid_argument& err)
    {
        FatalIOErrorInFunction(ph)
            << "Entries 'thresholds' / 'names' of " << ph.name() << ": "
            << err.what() << exit(FatalIOError);
    }
}
