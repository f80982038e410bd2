# mamp_planners (see issue: PotentialField planner)
