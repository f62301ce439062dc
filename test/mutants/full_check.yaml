# Written by the full mutation check (scripts/mutation_check.py with no budget) when every
# mutant was killed on a committed tree: the bounded check counts changes from `commit`
# and fills its budget with `seconds`.
commit: b7000679810f84e5f22cc4aed27e35d8e6dd62ff
date: '2026-12-18'
mutants: 130
killed: 130
minutes: 31.9
build_s: 7
baseline_s: 461
seconds:
  01_willingness_sign: 9.4
  02_utility_ignores_allocated_tasks: 8.8
  03_utility_is_distance: 9.4
  04_tie_break_larger_name: 9.1
  05_negative_willingness_kept: 9.5
  06_first_waits_for_all: 9.4
  07_first_waits_with_nobody_to_ask: 14.3
  08_refused_assignment_counts_as_success: 7.1
  09_own_reply_ignored: 5.9
  100_unit_willingness_ignores_members: 4.7
  101_partial_failure_keeps_linked: 4.6
  102_pending_needing_ignores_links: 3.8
  103_failure_candidate_by_capability_union: 3.4
  104_remaining_time_without_depot: 6.3
  105_executor_ignores_speed: 7.2
  106_unit_through_completed_tasks: 5.9
  107_unit_inserted_after_a_later_member: 6.2
  108_empty_plan_objective_unreported: 4.2
  109_unrouted_task_placed_on_agent_0: 4.9
  10_planner_called_after_success: 5.0
  110_overlay_planner_section_ignored: 3.6
  111_lone_bound_task_unchecked: 5.3
  112_live_mask_claims_capability_0: 5.3
  113_replan_retry_refused: 7.0
  114_viz_ignores_help_requests: 36.2
  115_gone_planner_waited_out: 11.4
  116_finished_mission_takes_input: 6.3
  117_intruder_holds_a_lock: 5.8
  118_report_with_nan_taken: 6.1
  119_help_request_never_resent: 5.9
  11_interact_state_left_open: 5.8
  120_tick_taken_twice: 6.4
  121_respawned_clock_restarts_at_zero: 29.1
  122_resumed_barrier_awaits_nobody: 3.9
  123_departed_agent_still_awaited: 7.1
  124_respawned_environment_starts_anew: 28.7
  125_journal_skips_task_locks: 6.4
  126_agent_state_not_latched: 30.2
  127_unannounced_tick_forgotten: 5.1
  128_torn_journal_line_replayed: 4.4
  129_unannounced_tick_not_told_again: 31.1
  12_no_idle_during_replan: 6.4
  130_orphaned_replan_forgotten_by_the_replay: 4.9
  13_replies_from_start_position: 6.5
  14_won_task_dropped: 5.5
  15_helpers_never_accept: 12.5
  16_eq5_draw_pinned_low: 4.3
  17_eq5_upper_bound_rounded_out: 4.4
  18_t_rp_local_repair_without_3: 6.2
  19_t_rp_replan_is_request_tick: 6.6
  20_m_d_in_seconds: 6.8
  21_victim_always_first_candidate: 4.1
  22_idle_agent_can_fail: 4.2
  23_failure_during_pending_replan: 6.0
  24_deterministic_tick_not_held: 5.5
  25_task_locks_never_released: 5.7
  26_planner_lock_kept_after_plan: 6.7
  27_planner_repair_credited_to_agents: 6.8
  28_task_lock_not_exclusive: 4.9
  29_lock_table_unsynchronised: 4.6
  30_makespan_without_last_tick: 3.9
  31_executions_count_first_completions: 4.0
  32_barrier_one_short: 4.2
  33_barrier_waits_for_departed: 4.1
  34_clock_rate_cap_ignored: 9.8
  35_ga_swap_ignores_capability: 5.3
  36_ga_insert_ignores_capability: 4.8
  37_ga_initial_ignores_capability: 4.7
  38_ga_swap_no_op: 5.3
  39_ga_no_elitism: 5.4
  40_ga_tournament_picks_worse: 5.4
  41_defaults_key_optional: 8.8
  42_route_time_ignores_duration: 8.0
  43_hung_agent_blocks_everything: 17.4
  44_integer_param_truncates_reals: 6.1
  45_sim_broken_helper_replies: 7.0
  46_failed_agent_releases_every_lock: 5.2
  47_notices_on_the_main_spinner: 15.8
  48_crash_not_detected: 4.3
  49_hang_not_detected: 4.1
  50_dead_agent_still_awaited: 5.3
  51_orphans_only_from_the_dead_agent: 5.2
  52_dead_agent_keeps_task_locks: 5.2
  53_clock_keeps_waiting_for_the_dead: 33.4
  54_leaving_only_in_its_tick: 4.2
  55_restarted_planner_not_noticed: 10.7
  56_respawned_planner_waits_for_a_newer_world: 30.8
  57_replan_never_retried: 7.7
  58_replies_not_deduplicated: 7.1
  59_help_request_not_resent: 35.2
  60_state_not_resent: 6.3
  61_world_state_not_resent: 41.7
  62_non_scalar_key_escapes: 51.8
  63_real_fault_during_pending_replan: 7.8
  64_task_nobody_can_do_not_aborted: 5.6
  65_partial_victim_keeps_lost_tasks: 5.4
  66_partial_takes_an_unshared_capability: 4.3
  67_partial_victim_breaks: 5.6
  68_agents_fall_back_to_the_planner: 5.4
  69_strategy_ignored: 15.4
  70_allocation_round_misses_a_task: 5.8
  71_first_failure_drawn_before_allocation: 5.3
  72_forecast_appends_won_tasks: 5.7
  73_latency_ignores_replan_cost: 5.3
  74_seeded_model_lets_every_reply_through: 5.5
  75_seeded_own_reply_always_seen: 5.4
  76_failure_kind_not_recorded: 4.5
  77_failed_link_never_remade: 23.9
  78_relink_on_first_shortfall: 34.0
  79_failed_agent_not_marked: 5.8
  80_work_starts_with_travel: 4.5
  81_reply_routed_to_responder: 19.0
  82_name_index_trusts_stale_hit: 82.6
  83_machines_file_ignored: 16.9
  84_tick_before_its_world_state: 57.0
  85_negotiators_not_awaited: 20.8
  86_precede_read_backwards: 12.4
  87_depot_not_nearest: 13.8
  88_precedence_cycle_accepted: 13.9
  89_repair_keeps_order: 12.4
  90_group_pin_ignored: 75.5
  91_enhanced_slot_ignores_predecessors: 9.7
  92_two_opt_reverses_linked: 6.9
  93_evaluator_ignores_depots: 8.8
  94_objective_ignores_sum: 13.1
  95_replan_forgets_fixed_predecessor: 13.8
  96_depot_drive_skipped: 11.5
  97_chain_negotiated_task_by_task: 9.1
  98_unit_inserted_out_of_order: 8.4
  99_makespan_ignores_arrival: 6.3
results:
  01_willingness_sign: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesComeFromTheSnapshotOfTheRound, AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit, PartialFailure.TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest,
    ...]'
  02_utility_ignores_allocated_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute, Willingness.UtilityIsOneOverMinimumDistance]'
  03_utility_is_distance: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesComeFromTheSnapshotOfTheRound, AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute, RepairForecast.FullFailureRoundWinnersRoutesAndEstimates,
    ...]'
  04_tie_break_larger_name: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.TieGoesToTheSmallerNameWhateverTheArrivalOrder, Negotiation.TiesGoToTheSmallerNameWhateverTheOrder]'
  05_negative_willingness_kept: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.NobodyWillingFailsAndCallsThePlannerOnce, Negotiator.OneFailedTaskOfSeveralStillCallsThePlannerAfterAllAreNegotiated,
    Negotiator.IncapableNegotiatorIsNoCandidate, ...]'
  06_first_waits_for_all: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.FirstStopsAtTheFirstCheckThatFindsAReply, Negotiation.ReplyPolicies]'
  07_first_waits_with_nobody_to_ask: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.FirstWithNobodyToAskDoesNotWait]'
  08_refused_assignment_counts_as_success: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.WinnerThatRefusesTheAssignmentFailsTheNegotiation]'
  09_own_reply_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.OwnReplyCompetesAndWinsWithoutAnAssignCall, Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck]'
  100_unit_willingness_ignores_members: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit]'
  101_partial_failure_keeps_linked: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.APartialFailureDropsTheWholeUnit]'
  102_pending_needing_ignores_links: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.LinkedTasksNeedOneAgentForTheWholeUnit]'
  103_failure_candidate_by_capability_union: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.LinkedTasksNeedOneAgentForTheWholeUnit]'
  104_remaining_time_without_depot: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RouteTime.AnAgentAtItsOwnSpeedEndsAtTheNearestDepot]'
  105_executor_ignores_speed: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RouteExecutor.DrivesAtItsOwnSpeed]'
  106_unit_through_completed_tasks: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Precedence.UnitsFollowThePairsBetweenUncompletedTasks]'
  107_unit_inserted_after_a_later_member: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RouteExecutor.InsertsBeforeALaterLinkedTaskAlreadyInTheRoute]'
  108_empty_plan_objective_unreported: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.AnEmptyProblemReportsTheDriveToTheDepots]'
  109_unrouted_task_placed_on_agent_0: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Precedence.ATaskInNoRouteBreaksItsPairsAndItsPin]'
  10_planner_called_after_success: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.SuccessAwardsTheHighestValueAndNeverCallsThePlanner, Negotiator.LockHeldByAnotherAgentSkipsTheTaskWithoutARequest]'
  110_overlay_planner_section_ignored: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GaParams.AnOverlayChangesWhatItsPlannerSectionNames]'
  111_lone_bound_task_unchecked: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.ALoneTaskBoundToAnAgentThatCannotDoItIsInfeasible]'
  112_live_mask_claims_capability_0: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.InfeasibleWhenNoLiveAgentHasCapabilityZero]'
  113_replan_retry_refused: 'killed: _ctest_glocal_system_tests_rostest_planner_requests.test'
  114_viz_ignores_help_requests: 'killed: _ctest_glocal_system_tests_rostest_viz_negotiation.test'
  115_gone_planner_waited_out: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [PlanWatch.APlannerSeenGoneEndsTheWaitAtTheFirstProbe]'
  116_finished_mission_takes_input: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheEndComesOnceAndNoInputIsTakenAfterIt, EnvironmentSession.AShutdownKeepsWhatWasDoneAndSaysWhichTickItInterrupted,
    EnvironmentSession.ANoticeGoesInOrderAndOnlyThoseItMayHaveReachedAreAwaited, ...]'
  117_intruder_holds_a_lock: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSessionBoundary.ALockInAnUnknownOrDeadNameOrForAnUnknownTaskIsRefusedAndChangesNothing]'
  118_report_with_nan_taken: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSessionBoundary.AStateWithABadNumberCodeOrTaskIsRefused]'
  119_help_request_never_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [NegotiatorConfigOf.EveryFieldComesFromTheRunAndTheAgent]'
  11_interact_state_left_open: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.StoppedNegotiatorStillLeavesTheInteractState]'
  120_tick_taken_twice: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.ATickSentAgainIsTakenOnce]'
  121_respawned_clock_restarts_at_zero: 'killed: glocal_fault_clock_crash_mid_route'
  122_resumed_barrier_awaits_nobody: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.ARespawnedClockResumesAtTheClosedTickAndWaitsOnlyForWhomItAwaited]'
  123_departed_agent_still_awaited: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheBarrierStateIsTheLastAnnouncedTickLessWhoLeftSince]'
  124_respawned_environment_starts_anew: 'killed: glocal_fault_environment_crash_mid_route'
  125_journal_skips_task_locks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.ARespawnAtAnyPointGoesOnExactlyAsTheUndisturbedRun]'
  126_agent_state_not_latched: 'killed: glocal_fault_environment_crash_mid_route'
  127_unannounced_tick_forgotten: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.AReplayTellsWhatWasLeftUndoneAndTheEnd]'
  128_torn_journal_line_replayed: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [JournalFile.AFileIsThisRunsOrStartedAnewAndAnUnfinishedLastLineIsDropped]'
  129_unannounced_tick_not_told_again: 'killed: glocal_fault_environment_crash_during_notices'
  12_no_idle_during_replan: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.IdlesWhileReplanPendingAndWaitsForTheDeterministicPlan, AgentCore.RealTimeReplanIdlesUntilThePlanArrivesThenAdoptsIt]'
  130_orphaned_replan_forgotten_by_the_replay: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [SessionJournal.AReplanWhoseRequesterDiedIsStillToFollowUpAfterTheReplay]'
  13_replies_from_start_position: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute]'
  14_won_task_dropped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.WonTasksJoinAtTheNextTickInTaskOrder, AgentCore.NegotiatesAChainAsOneUnitAndInsertsItWhole]'
  15_helpers_never_accept: 'killed: _ctest_glocal_system_tests_rostest_mission_failures__approach_glocal__failures_1.test'
  16_eq5_draw_pinned_low: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.DrawsSpreadOverTheWholeWindow, FailureInjector.WindowBoundsRoundInward]'
  17_eq5_upper_bound_rounded_out: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.WindowBoundsRoundInward]'
  18_t_rp_local_repair_without_3: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterALocalRepairTheNextFailureCountsFromFailurePlusLocalRepairTicks, RefereeFaults.RealFaultGoesFirstAndAnInjectedFailureDueThenFollowsAtTheNextTick]'
  19_t_rp_replan_is_request_tick: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, Referee.FailureDueDuringAPendingReplanWaitsForThePlan]'
  20_m_d_in_seconds: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.MissionDurationIsConvertedFromSecondsToTicks]'
  21_victim_always_first_candidate: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [FailureInjector.VictimIsAnyCandidate, Referee.VictimIsDrawnAmongAllCandidates]'
  22_idle_agent_can_fail: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.ANoticeGoesInOrderAndOnlyThoseItMayHaveReachedAreAwaited, EnvironmentSession.AnInjectedVictimIsToldFirstThenEverySurvivor,
    Referee.FirstFailureTickIsEquationFiveFromTickZero, ...]'
  23_failure_during_pending_replan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.FailureDueDuringAPendingReplanWaitsForThePlan]'
  24_deterministic_tick_not_held: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, RefereeFaults.PlannerLockGivenUpBeforeThePlanEndsTheMission]'
  25_task_locks_never_released: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.TaskLocksLastOneTickAndAreExclusive]'
  26_planner_lock_kept_after_plan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival]'
  27_planner_repair_credited_to_agents: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.AfterAGlobalReplanTheNextFailureCountsFromThePlansArrival, SessionJournal.ARespawnAtAnyPointGoesOnExactlyAsTheUndisturbedRun]'
  28_task_lock_not_exclusive: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LockTable.OneNegotiatorPerTask, LockTable.ExactlyOneWinnerAmongConcurrentContenders, Referee.TaskLocksLastOneTickAndAreExclusive,
    ...]'
  29_lock_table_unsynchronised: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test'
  30_makespan_without_last_tick: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [Referee.MissionEndsAtTheLastCompletionWithoutAnotherFailure, WorldBook.FirstCompletionAndRepeatedExecutions,
    WorldBook.MakespanBeforeAndAtTheFirstCompletion, ...]'
  31_executions_count_first_completions: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.FirstCompletionAndRepeatedExecutions, MissionResult.YamlHasTheDesignFields]'
  32_barrier_one_short: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.DoesNotAdvanceWhileANotifiedAgentIsNegotiating, TickBarrier.AnAgentMayReportBeforeTheLeaderNamesIt, TickBarrier.LeavingParticipantIsNoLongerAwaited,
    ...]'
  33_barrier_waits_for_departed: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.LeavingParticipantIsNoLongerAwaited, TickBarrier.DeadParticipantReportedGoneInAnyTick]'
  34_clock_rate_cap_ignored: 'killed: _ctest_glocal_system_tests_rostest_clock_rate.test'
  35_ga_swap_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskSwapKeepsFeasibility, Mutations.MixedKeepsFeasibility, Mutations.ShrinkRefusesWhenOnlyTheVictimIsCapable,
    ...]'
  36_ga_insert_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskInsertKeepsFeasibility, Mutations.MixedKeepsFeasibility, GeneticPlanner.FeasibleAndNeverWorseThanBestInitial,
    ...]'
  37_ga_initial_ignores_capability: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.TaskSwapKeepsFeasibility, Mutations.TaskInsertKeepsFeasibility, Mutations.AgentGrowKeepsFeasibility,
    ...]'
  38_ga_swap_no_op: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  39_ga_no_elitism: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.ElitismNeverLosesTheBestPlan, ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  40_ga_tournament_picks_worse: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BeatsRandomFeasiblePlans, ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
  41_defaults_key_optional: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RunConfig.EveryKeyOfEveryDefaultsFileIsRequired]'
  42_route_time_ignores_duration: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Routes.OpenTourHandComputed, Routes.ClosedTourAddsWayHome, PlanIo.RoundTripAndMakespan]'
  43_hung_agent_blocks_everything: 'killed: glocal_environment_watchdog'
  44_integer_param_truncates_reals: 'killed: _ctest_glocal_ros_rostest_test_params.test'
  45_sim_broken_helper_replies: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.TheVictimNegotiatesNothingAndLeavesWithItsWorldState]'
  46_failed_agent_releases_every_lock: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LockTable.FailedAgentReleasesItsTaskLocksOnly]'
  47_notices_on_the_main_spinner: 'killed: glocal_environment_watchdog'
  48_crash_not_detected: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LivenessMonitor.ADroppedLinkIsACrashAndSilenceIsAHang, LivenessMonitor.ALinkDownOnceAndBackUpIsNoCrash]'
  49_hang_not_detected: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LivenessMonitor.ADroppedLinkIsACrashAndSilenceIsAHang]'
  50_dead_agent_still_awaited: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.TheBarrierStateIsTheLastAnnouncedTickLessWhoLeftSince, EnvironmentSession.ADeadAgentIsAskedNothing,
    EnvironmentSession.AgentsGoneBeforeTheStartAreListedInOrder, ...]'
  51_orphans_only_from_the_dead_agent: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [EnvironmentSession.ADeadAgentIsAskedNothing, RefereeFaults.CrashedAgentIsNoLongerAwaitedAndItsTasksAreAnnouncedAtTheNextClosedTick,
    RefereeFaults.CompletedTasksAreNotRepairedAndADeadAgentsStateOfTheTickIsDropped, ...]'
  52_dead_agent_keeps_task_locks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.CrashedAgentIsNoLongerAwaitedAndItsTasksAreAnnouncedAtTheNextClosedTick]'
  53_clock_keeps_waiting_for_the_dead: 'killed: glocal_fault_negotiator_crash_mid_negotiation'
  54_leaving_only_in_its_tick: 'killed: _ctest_glocal_clock_gtest_glocal_clock_test [TickBarrier.DeadParticipantReportedGoneInAnyTick]'
  55_restarted_planner_not_noticed: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [PlanWatch.APlannerThatStartsAgainAfterTheRequestKnowsNothingOfIt]'
  56_respawned_planner_waits_for_a_newer_world: 'killed: glocal_fault_planner_crash_during_replan'
  57_replan_never_retried: 'killed: _ctest_glocal_core_gtest_glocal_core_test [ReplanRetry.FailedFirstRequestIsRetriedWithoutWaiting, ReplanRetry.PlannerLostAfterAcceptingIsAskedAgain, ReplanRetry.GivesUpAfterTheLastRetry,
    ...]'
  58_replies_not_deduplicated: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.ASecondReplyOfTheSameResponderReplacesItsFirst]'
  59_help_request_not_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyCollector.LostRequestIsSentAgainUntilTheRepliesAreIn]'
  60_state_not_resent: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentSession.AStateGoesAgainUntilItsWorldStateComes]'
  61_world_state_not_resent: 'killed: glocal_fault_message_loss_5_percent_glocal'
  62_non_scalar_key_escapes: 'killed: glocal_fuzz_readers'
  63_real_fault_during_pending_replan: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.RealFaultDuringAPendingReplanWaitsForThePlanAndOneTickMore]'
  64_task_nobody_can_do_not_aborted: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeFaults.ATaskNoSurvivorCanDoEndsTheMissionWithTheReason]'
  65_partial_victim_keeps_lost_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.APartialFailureDropsTheWholeUnit, PartialFailure.TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest,
    PartialFailure.AnAgentNeverToldOfItsLossLearnsItFromTheWorldState]'
  66_partial_takes_an_unshared_capability: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereePartial.APartialFailureTakesTheOnlyCapabilityAnotherLiveAgentAlsoHas, RefereePartial.TheOutcomeNamesTheLostCapabilityAndTheTasksThatNeedIt,
    RefereePartial.PartialWaitsWhileNoCapabilityCanGoAndMixedFallsBackToAFullFailure, ...]'
  67_partial_victim_breaks: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereePartial.APartialFailureTakesTheOnlyCapabilityAnotherLiveAgentAlsoHas]'
  68_agents_fall_back_to_the_planner: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.WithoutPlannerFallbackAFailedNegotiationLeavesTheTaskUnplaced]'
  69_strategy_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.AStrategyThatSaysPlannerSkipsTheNegotiationAndCallsThePlannerAtOnce]'
  70_allocation_round_misses_a_task: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeAgents.TickZeroIsAnAllocationRoundOverEveryTaskAndNoFailureIsDrawnBeforeItIsInPlace]'
  71_first_failure_drawn_before_allocation: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [RefereeAgents.TickZeroIsAnAllocationRoundOverEveryTaskAndNoFailureIsDrawnBeforeItIsInPlace]'
  72_forecast_appends_won_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RepairForecast.FullFailureRoundWinnersRoutesAndEstimates]'
  73_latency_ignores_replan_cost: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [RepairStrategy.EachRuleAtItsThreshold, RepairStrategy.TheRunsStrategyFromItsParameters]'
  74_seeded_model_lets_every_reply_through: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck, SeededReplies.TheFirstCheckFindsWhatHadArrivedAndNothingDependsOnArrivalOrder,
    SeededReplies.DelaysAreUniformOverTheirRange]'
  75_seeded_own_reply_always_seen: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [Negotiator.FirstSeededDecidesOnTheRepliesItsModelLetsThroughTheFirstCheck]'
  76_failure_kind_not_recorded: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [MissionResult.YamlHasTheDesignFields]'
  77_failed_link_never_remade: 'killed: _ctest_glocal_system_tests_rostest_relink.test'
  78_relink_on_first_shortfall: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RelinkRule.ShortInTwoChecksInARowIsRemade, RelinkRule.ShortOnceThenWholeIsNotRemade, RelinkRule.StartsOverAfterRemaking]'
  79_failed_agent_not_marked: 'killed: _ctest_glocal_viz_gtest_glocal_viz_test [MissionView.WorldStateShowsRoutesDoneTasksFailuresAndThePlanner]'
  80_work_starts_with_travel: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.EachCompletionKnowsWhenItsTravelAndItsWorkStarted]'
  81_reply_routed_to_responder: 'killed: _ctest_glocal_system_tests_rostest_local_repair.test'
  82_name_index_trusts_stale_hit: 'killed: _ctest_glocal_core_gtest_glocal_core_test [NameIndex.FollowsEditsMadeAfterALookUp]'
  83_machines_file_ignored: 'killed: glocal_multi_machine'
  84_tick_before_its_world_state: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [TickRunnable.ATickWaitsForTheWorldStateOfTheTickBefore, AgentSession.ATickAheadOfItsWorldStateRunsWhenThatWorldStateComes]'
  85_negotiators_not_awaited: 'killed: _ctest_glocal_system_tests_rostest_local_repair.test'
  86_precede_read_backwards: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Ectsp.ReadsTheTablesAsAMission, Ectsp.ObjectiveMatchesAHandComputation, Ectsp.InstanceZeroOptimumByExhaustiveSearch]'
  87_depot_not_nearest: 'killed: _ctest_glocal_core_gtest_glocal_core_test [RouteTime.AnAgentAtItsOwnSpeedEndsAtTheNearestDepot, Ectsp.ObjectiveMatchesAHandComputation]'
  88_precedence_cycle_accepted: 'killed: _ctest_glocal_core_gtest_glocal_core_test [Ectsp.MalformedTablesNameFileAndLine, MissionExtensions.BadPrecedenceAndWeightsAreRejected]'
  89_repair_keeps_order: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, PrecedenceRepair.SwapsAPairThatIsOutOfOrderInItsSlots, PrecedenceRepair.LeavesGenesThatKeepEveryPairAlone,
    ...]'
  90_group_pin_ignored: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  91_enhanced_slot_ignores_predecessors: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  92_two_opt_reverses_linked: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective, EnhancedSearch.EveryMoveKeepsPrecedencePinsAndCapabilities]'
  93_evaluator_ignores_depots: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Evaluator.EqualsCoreMakespan, Evaluator.ObjectiveWithDepotsWeightsAndSpeedsMatchesTheReference, GeneticPlanner.BothModesKeepPrecedenceAndReportTheObjective,
    ...]'
  94_objective_ignores_sum: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Evaluator.HandWorkedObjective, GeneticPlanner.AnEmptyProblemReportsTheDriveToTheDepots]'
  95_replan_forgets_fixed_predecessor: 'killed: _ctest_glocal_core_gtest_glocal_core_test [PlanningProblem.ASuccessorOfATaskInProgressIsBoundToItsAgent, PlanningProblem.AGroupNoLiveAgentCanDoIsInfeasible,
    PlanningProblem.ALoneTaskBoundToAnAgentThatCannotDoItIsInfeasible]'
  96_depot_drive_skipped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.DrivesToItsDepotAfterItsLastTaskButNotDuringAReplan]'
  97_chain_negotiated_task_by_task: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.NegotiatesAChainAsOneUnitAndInsertsItWhole, AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit, AgentCore.APartialFailureDropsTheWholeUnit]'
  98_unit_inserted_out_of_order: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.NegotiatesAChainAsOneUnitAndInsertsItWhole]'
  99_makespan_ignores_arrival: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [WorldBook.WithDepotsTheMissionEndsWhenEveryLiveAgentIsThere]'
