# Written by the full mutation check (scripts/mutation_check.py with no budget) when every
# mutant was killed on a committed tree: the bounded check counts changes from `commit`
# and fills its budget with `seconds`.
commit: 1e66e73f1ec999df49f991ca438ae84ae84c77f5
date: '2026-12-18'
mutants: 148
killed: 148
minutes: 22.8
build_s: 7
baseline_s: 411
seconds:
  01_willingness_sign: 4.3
  02_utility_ignores_allocated_tasks: 4.1
  03_utility_is_distance: 4.1
  04_tie_break_larger_name: 4.1
  05_negative_willingness_kept: 4.1
  06_first_waits_for_all: 3.9
  07_first_waits_with_nobody_to_ask: 8.9
  08_refused_assignment_counts_as_success: 4.0
  09_own_reply_ignored: 3.9
  100_unit_willingness_ignores_members: 3.9
  101_partial_failure_keeps_linked: 3.9
  102_pending_needing_ignores_links: 2.8
  103_failure_candidate_by_capability_union: 2.5
  104_remaining_time_without_depot: 4.6
  105_executor_ignores_speed: 5.4
  106_unit_through_completed_tasks: 4.5
  107_unit_inserted_after_a_later_member: 5.1
  108_empty_plan_objective_unreported: 3.9
  109_unrouted_task_placed_on_agent_0: 5.0
  10_planner_called_after_success: 5.3
  110_overlay_planner_section_ignored: 3.8
  111_lone_bound_task_unchecked: 5.0
  112_live_mask_claims_capability_0: 4.7
  113_replan_retry_refused: 7.0
  114_viz_ignores_help_requests: 34.9
  115_gone_planner_waited_out: 9.2
  116_finished_mission_takes_input: 2.9
  117_intruder_holds_a_lock: 2.7
  118_report_with_nan_taken: 2.6
  119_help_request_never_resent: 4.1
  11_interact_state_left_open: 4.0
  120_tick_taken_twice: 3.9
  121_respawned_clock_restarts_at_zero: 26.6
  122_resumed_barrier_awaits_nobody: 2.4
  123_departed_agent_still_awaited: 2.7
  124_respawned_environment_starts_anew: 26.9
  125_journal_skips_task_locks: 2.6
  126_agent_state_not_latched: 26.8
  127_unannounced_tick_forgotten: 2.8
  128_torn_journal_line_replayed: 2.8
  129_unannounced_tick_not_told_again: 29.2
  12_no_idle_during_replan: 4.0
  130_orphaned_replan_forgotten_by_the_replay: 3.0
  131_won_task_append_ignored: 4.1
  132_live_replies_from_snapshot: 4.0
  133_forecast_ignores_append: 4.3
  134_shrink_bound_without_margin: 4.0
  135_sketch_ahead_on_its_bound_taken_as_ahead: 3.1
  136_shrink_bound_ignores_inserted_tasks: 3.9
  137_mutation_threshold_truncated: 6.5
  138_sketched_winner_unwritten: 5.9
  139_copied_winner_not_kept: 3.3
  13_replies_from_start_position: 4.4
  140_slot_freed_a_generation_early: 3.3
  141_sketch_parent_not_kept: 3.1
  142_elite_not_kept: 3.2
  143_shrink_table_kept_for_a_new_chromosome: 3.3
  144_shrink_skips_the_wrong_segment: 3.8
  145_enhanced_routes_not_reoptimised: 5.2
  146_grid_paths_cut_corners: 5.8
  147_movingai_rows_from_the_bottom: 6.1
  148_map_server_unknown_cells_free: 7.1
  14_won_task_dropped: 5.7
  15_helpers_never_accept: 8.4
  16_eq5_draw_pinned_low: 3.2
  17_eq5_upper_bound_rounded_out: 3.0
  18_t_rp_local_repair_without_3: 3.0
  19_t_rp_replan_is_request_tick: 3.2
  20_m_d_in_seconds: 3.2
  21_victim_always_first_candidate: 3.4
  22_idle_agent_can_fail: 3.3
  23_failure_during_pending_replan: 3.3
  24_deterministic_tick_not_held: 3.5
  25_task_locks_never_released: 3.2
  26_planner_lock_kept_after_plan: 2.9
  27_planner_repair_credited_to_agents: 2.8
  28_task_lock_not_exclusive: 2.8
  29_lock_table_unsynchronised: 2.7
  30_makespan_without_last_tick: 2.8
  31_executions_count_first_completions: 2.7
  32_barrier_one_short: 2.8
  33_barrier_waits_for_departed: 2.4
  34_clock_rate_cap_ignored: 6.6
  35_ga_swap_ignores_capability: 3.4
  36_ga_insert_ignores_capability: 3.2
  37_ga_initial_ignores_capability: 2.7
  38_ga_swap_no_op: 3.4
  39_ga_no_elitism: 3.4
  40_ga_tournament_picks_worse: 3.3
  41_defaults_key_optional: 4.7
  42_route_time_ignores_duration: 4.9
  43_hung_agent_blocks_everything: 9.5
  44_integer_param_truncates_reals: 4.9
  45_sim_broken_helper_replies: 4.9
  46_failed_agent_releases_every_lock: 3.2
  47_notices_on_the_main_spinner: 7.7
  48_crash_not_detected: 2.8
  49_hang_not_detected: 2.8
  50_dead_agent_still_awaited: 2.8
  51_orphans_only_from_the_dead_agent: 2.9
  52_dead_agent_keeps_task_locks: 3.0
  53_clock_keeps_waiting_for_the_dead: 29.7
  54_leaving_only_in_its_tick: 2.4
  55_restarted_planner_not_noticed: 9.1
  56_respawned_planner_waits_for_a_newer_world: 29.1
  57_replan_never_retried: 4.9
  58_replies_not_deduplicated: 5.2
  59_help_request_not_resent: 34.8
  60_state_not_resent: 5.0
  61_world_state_not_resent: 27.7
  62_non_scalar_key_escapes: 50.4
  63_real_fault_during_pending_replan: 4.4
  64_task_nobody_can_do_not_aborted: 2.8
  65_partial_victim_keeps_lost_tasks: 4.2
  66_partial_takes_an_unshared_capability: 3.1
  67_partial_victim_breaks: 2.8
  68_agents_fall_back_to_the_planner: 4.2
  69_strategy_ignored: 14.0
  70_allocation_round_misses_a_task: 3.1
  71_first_failure_drawn_before_allocation: 2.7
  72_forecast_appends_won_tasks: 4.2
  73_latency_ignores_replan_cost: 4.1
  74_seeded_model_lets_every_reply_through: 3.8
  75_seeded_own_reply_always_seen: 3.7
  76_failure_kind_not_recorded: 2.7
  77_failed_link_never_remade: 22.1
  78_relink_on_first_shortfall: 4.8
  79_failed_agent_not_marked: 4.5
  80_work_starts_with_travel: 3.9
  81_reply_routed_to_responder: 18.4
  82_name_index_trusts_stale_hit: 10.6
  83_machines_file_ignored: 10.8
  84_tick_before_its_world_state: 4.4
  85_negotiators_not_awaited: 7.5
  86_precede_read_backwards: 4.9
  87_depot_not_nearest: 4.8
  88_precedence_cycle_accepted: 4.7
  89_repair_keeps_order: 4.8
  90_group_pin_ignored: 5.8
  91_enhanced_slot_ignores_predecessors: 5.4
  92_two_opt_reverses_linked: 3.5
  93_evaluator_ignores_depots: 3.6
  94_objective_ignores_sum: 5.2
  95_replan_forgets_fixed_predecessor: 5.7
  96_depot_drive_skipped: 6.1
  97_chain_negotiated_task_by_task: 4.3
  98_unit_inserted_out_of_order: 4.5
  99_makespan_ignores_arrival: 3.2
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
  134_shrink_bound_without_margin: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ShrinkBound.HoldsWhereDetoursVanish]'
  135_sketch_ahead_on_its_bound_taken_as_ahead: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  136_shrink_bound_ignores_inserted_tasks: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [ShrinkBound.HandComputedTwoAgentsOnALine, ShrinkBound.NeverAboveTheChildAndTheSketchIsThePlainShrinksChild]'
  137_mutation_threshold_truncated: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Rng.Below53IsChance]'
  138_sketched_winner_unwritten: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  139_copied_winner_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  13_replies_from_start_position: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [AgentCore.RepliesUseWhereTheAgentIsNowAndItsRoute]'
  140_slot_freed_a_generation_early: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.FeasibleAndNeverWorseThanBestInitial]'
  141_sketch_parent_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  142_elite_not_kept: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.ElitismNeverLosesTheBestPlan]'
  143_shrink_table_kept_for_a_new_chromosome: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test'
  144_shrink_skips_the_wrong_segment: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [Mutations.AgentGrowKeepsFeasibility, Mutations.AgentShrinkKeepsFeasibility, Mutations.MixedKeepsFeasibility,
    ...]'
  145_enhanced_routes_not_reoptimised: 'killed: glocal_planner_enhanced_quality'
  146_grid_paths_cut_corners: 'killed: _ctest_glocal_core_gtest_glocal_core_test [GridPaths.HandComputedLengthsAroundAWallWithoutCuttingCorners]'
  147_movingai_rows_from_the_bottom: 'killed: _ctest_glocal_core_gtest_glocal_core_test [GridMap.MovingAiRowsFromTheTopAndCellCentres, GridPaths.HandComputedLengthsAroundAWallWithoutCuttingCorners]'
  148_map_server_unknown_cells_free: 'killed: _ctest_glocal_core_gtest_glocal_core_test [GridMap.MapServerThresholdsNegateAndOrigin]'
  14_won_task_dropped: 'killed: _ctest_glocal_agent_gtest_glocal_agent_test [WonTaskInsertion.CheapestGoesWhereTheRouteGrowsLeast, WonTaskInsertion.TheForecastAppendsAsTheAgentsDo, ReplyState.SnapshotRepliesIgnoreWhatTheRoundHasAwardedLive,
    ...]'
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
  40_ga_tournament_picks_worse: 'killed: _ctest_glocal_planner_gtest_glocal_planner_test [GeneticPlanner.BeatsRandomFeasiblePlans, GeneticPlanner.SketchedChildrenGiveThePlainGAsPlans, ReferenceMutations.GeneticPlannerGivesTheSeedImplementationsMakespans]'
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
