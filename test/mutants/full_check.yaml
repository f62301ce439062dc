# Written by the full mutation check (scripts/mutation_check.py with no budget) when every
# mutant was killed on a committed tree: the bounded check counts changes from `commit`
# and fills its budget with `seconds`.
commit: 59bc20862c53095d26ab58168ff11b65fbc5f22e
date: '2026-12-18'
mutants: 133
killed: 133
minutes: 26.2
build_s: 8
baseline_s: 423
seconds:
  01_willingness_sign: 4.6
  02_utility_ignores_allocated_tasks: 4.3
  03_utility_is_distance: 4.2
  04_tie_break_larger_name: 4.3
  05_negative_willingness_kept: 4.2
  06_first_waits_for_all: 4.1
  07_first_waits_with_nobody_to_ask: 9.0
  08_refused_assignment_counts_as_success: 4.3
  09_own_reply_ignored: 4.3
  100_unit_willingness_ignores_members: 4.7
  101_partial_failure_keeps_linked: 4.7
  102_pending_needing_ignores_links: 2.7
  103_failure_candidate_by_capability_union: 2.5
  104_remaining_time_without_depot: 4.6
  105_executor_ignores_speed: 5.6
  106_unit_through_completed_tasks: 4.7
  107_unit_inserted_after_a_later_member: 5.8
  108_empty_plan_objective_unreported: 3.7
  109_unrouted_task_placed_on_agent_0: 5.0
  10_planner_called_after_success: 5.9
  110_overlay_planner_section_ignored: 3.8
  111_lone_bound_task_unchecked: 5.6
  112_live_mask_claims_capability_0: 5.3
  113_replan_retry_refused: 11.8
  114_viz_ignores_help_requests: 34.7
  115_gone_planner_waited_out: 9.5
  116_finished_mission_takes_input: 4.8
  117_intruder_holds_a_lock: 4.4
  118_report_with_nan_taken: 4.4
  119_help_request_never_resent: 4.9
  11_interact_state_left_open: 4.8
  120_tick_taken_twice: 5.0
  121_respawned_clock_restarts_at_zero: 32.9
  122_resumed_barrier_awaits_nobody: 2.5
  123_departed_agent_still_awaited: 4.5
  124_respawned_environment_starts_anew: 30.0
  125_journal_skips_task_locks: 4.5
  126_agent_state_not_latched: 35.7
  127_unannounced_tick_forgotten: 3.9
  128_torn_journal_line_replayed: 3.0
  129_unannounced_tick_not_told_again: 32.9
  12_no_idle_during_replan: 4.7
  130_orphaned_replan_forgotten_by_the_replay: 3.4
  131_won_task_append_ignored: 4.1
  132_live_replies_from_snapshot: 3.9
  133_forecast_ignores_append: 4.2
  13_replies_from_start_position: 4.8
  14_won_task_dropped: 4.0
  15_helpers_never_accept: 10.3
  16_eq5_draw_pinned_low: 2.8
  17_eq5_upper_bound_rounded_out: 2.7
  18_t_rp_local_repair_without_3: 4.3
  19_t_rp_replan_is_request_tick: 4.4
  20_m_d_in_seconds: 4.7
  21_victim_always_first_candidate: 3.2
  22_idle_agent_can_fail: 2.9
  23_failure_during_pending_replan: 4.2
  24_deterministic_tick_not_held: 3.9
  25_task_locks_never_released: 3.9
  26_planner_lock_kept_after_plan: 4.0
  27_planner_repair_credited_to_agents: 3.9
  28_task_lock_not_exclusive: 2.7
  29_lock_table_unsynchronised: 2.7
  30_makespan_without_last_tick: 2.7
  31_executions_count_first_completions: 2.7
  32_barrier_one_short: 2.8
  33_barrier_waits_for_departed: 2.3
  34_clock_rate_cap_ignored: 11.0
  35_ga_swap_ignores_capability: 3.6
  36_ga_insert_ignores_capability: 3.4
  37_ga_initial_ignores_capability: 2.8
  38_ga_swap_no_op: 3.5
  39_ga_no_elitism: 3.5
  40_ga_tournament_picks_worse: 3.4
  41_defaults_key_optional: 6.3
  42_route_time_ignores_duration: 4.7
  43_hung_agent_blocks_everything: 14.9
  44_integer_param_truncates_reals: 7.3
  45_sim_broken_helper_replies: 5.1
  46_failed_agent_releases_every_lock: 3.3
  47_notices_on_the_main_spinner: 14.9
  48_crash_not_detected: 2.6
  49_hang_not_detected: 2.7
  50_dead_agent_still_awaited: 4.3
  51_orphans_only_from_the_dead_agent: 4.4
  52_dead_agent_keeps_task_locks: 4.3
  53_clock_keeps_waiting_for_the_dead: 29.8
  54_leaving_only_in_its_tick: 2.4
  55_restarted_planner_not_noticed: 9.0
  56_respawned_planner_waits_for_a_newer_world: 34.5
  57_replan_never_retried: 5.1
  58_replies_not_deduplicated: 6.1
  59_help_request_not_resent: 35.4
  60_state_not_resent: 4.6
  61_world_state_not_resent: 33.3
  62_non_scalar_key_escapes: 49.0
  63_real_fault_during_pending_replan: 5.0
  64_task_nobody_can_do_not_aborted: 4.0
  65_partial_victim_keeps_lost_tasks: 4.9
  66_partial_takes_an_unshared_capability: 2.9
  67_partial_victim_breaks: 4.3
  68_agents_fall_back_to_the_planner: 4.6
  69_strategy_ignored: 14.4
  70_allocation_round_misses_a_task: 3.9
  71_first_failure_drawn_before_allocation: 3.9
  72_forecast_appends_won_tasks: 4.1
  73_latency_ignores_replan_cost: 4.2
  74_seeded_model_lets_every_reply_through: 4.6
  75_seeded_own_reply_always_seen: 4.3
  76_failure_kind_not_recorded: 2.7
  77_failed_link_never_remade: 21.7
  78_relink_on_first_shortfall: 30.1
  79_failed_agent_not_marked: 3.4
  80_work_starts_with_travel: 3.0
  81_reply_routed_to_responder: 21.5
  82_name_index_trusts_stale_hit: 84.2
  83_machines_file_ignored: 9.6
  84_tick_before_its_world_state: 29.2
  85_negotiators_not_awaited: 10.9
  86_precede_read_backwards: 4.6
  87_depot_not_nearest: 4.5
  88_precedence_cycle_accepted: 4.6
  89_repair_keeps_order: 4.3
  90_group_pin_ignored: 49.9
  91_enhanced_slot_ignores_predecessors: 4.9
  92_two_opt_reverses_linked: 3.3
  93_evaluator_ignores_depots: 3.4
  94_objective_ignores_sum: 4.7
  95_replan_forgets_fixed_predecessor: 4.6
  96_depot_drive_skipped: 5.6
  97_chain_negotiated_task_by_task: 4.6
  98_unit_inserted_out_of_order: 3.7
  99_makespan_ignores_arrival: 2.6
results:
  01_willingness_sign: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesComeFromTheSnapshotOfTheRound, AgentCore.UnwillingWithoutEveryCapabilityOfTheUnit, PartialFailure.TheAgentDropsTheTasksItCanNoLongerDoAndKeepsTheRest,
    ...]'
  02_utility_ignores_allocated_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive, AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute,
    Willingness.UtilityIsOneOverMinimumDistance]'
  03_utility_is_distance: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive, AgentCore.RepliesComeFromTheSnapshotOfTheRound,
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
  107_unit_inserted_after_a_later_member: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.AppendKeepsTheOrderOfLinkedTasksOneOfWhichIsInTheRoute, RouteExecutor.InsertsBeforeALaterLinkedTaskAlreadyInTheRoute]'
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
  131_won_task_append_ignored: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.AppendPutsTheWonTaskLast]'
  132_live_replies_from_snapshot: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive]'
  133_forecast_ignores_append: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo]'
  13_replies_from_start_position: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute]'
  14_won_task_dropped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.CheapestGoesWhereTheRouteGrowsLeast, ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive, AgentCore.WonTasksJoinAtTheNextTickInTaskOrder]'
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
  29_lock_table_unsynchronised: 'killed: _ctest_glocal_environment_gtest_glocal_environment_test [LockTable.ExactlyOneWinnerAmongConcurrentContenders]'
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
  72_forecast_appends_won_tasks: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, RepairForecast.FullFailureRoundWinnersRoutesAndEstimates]'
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
