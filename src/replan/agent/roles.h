// The roles of the RePLan loop (spec §1) as interfaces with structured results: the high-level
// planner, the perceiver, the reward translator and the verifier. The loop depends only on these;
// llm_roles.h implements them over a ChatModel, reasoner/ without any model.
#pragma once

#include <string>
#include <vector>

#include "replan/agent/observation.h"

namespace replan {

// One catalogue object as the roles see it (no MuJoCo ids).
struct ObjectEntry {
  std::string name;                 // snake_case, e.g. "blue_mug"
  std::string category;             // e.g. "block"
  std::string colour;               // e.g. "red"; this seed's colour when randomised
  std::string description;          // optional free text
  std::vector<std::string> parts;   // full part names, e.g. "red_block_right_side"
  std::vector<std::string> joints;  // full articulation names, e.g. "wooden_cabinet_left_door"
  std::vector<std::string> joint_kinds;  // per joint: "hinge" (rad) or "slide" (m)
  std::vector<double> joint_closed;      // per joint: its value when closed
  std::vector<double> joint_open;        // per joint: its value when open (the sign: the way)
  bool movable = false;                  // a free body (can be picked up and pushed)
};

// "- blue_mug (blue mug): parts blue_mug_handle, ...", one object a line.
std::string FormatObjectList(const std::vector<ObjectEntry>& objects);

// One executed subtask and what the motion controller reported.
struct Attempt {
  std::string subtask;
  int depth = 0;          // recursion depth it ran at (0: the goal's own plan)
  bool success = false;
  std::string summary;    // e.g. "timeout after 2 attempts; primary cost 0.80 -> 0.79; touched blue_mug"
  std::string program;    // the reward program that ran; empty when none could be written
};

// "1. program:\n<program>\n   result: FAILED: <summary>", one entry per attempt; "none\n" when empty.
std::string FormatTried(const std::vector<Attempt>& attempts);

// A consensus answer of the perceiver to one question.
struct PerceiverAnswer {
  std::string question;
  std::string answer;                   // the most likely answer
  int agreeing_variants = 0;            // how many of the worded variants said it
  int variants = 0;                     // how many variants were asked
  std::vector<std::string> objects;     // objects the answer names, as the model wrote them
  std::vector<std::string> variant_answers;  // the raw answer of each variant, in order
  // Structured statements the answer rests on, in the predicate style the offline planner
  // reads ("blocks(blue_mug, fridge_door)", "closed(fridge_door)");
  // empty from a language model.
  std::vector<std::string> facts;
};

// Why a subtask failed: the perceiver's answers to the planner's questions.
struct Diagnosis {
  std::string subtask;
  std::string motion_report;  // what the motion controller reported of the failure it explains
  std::vector<PerceiverAnswer> answers;
  int after_attempts = 0;   // how many attempts Knowledge::attempts held when it was made
  bool accepted = true;     // false when the verifier rejected it
  bool inconclusive = false;  // accepted, but the answers name no single cause
  std::string reason;       // the verifier's reason when rejected or inconclusive
};

// What the planner knows: the goal, the objects, every attempt and every accepted diagnosis.
struct Knowledge {
  std::string goal;                        // the user's goal (the top-level task)
  std::vector<ObjectEntry> objects;        // the scene's catalogue objects
  std::vector<std::string> seen_objects;   // what the perceiver listed at the start (or last)
  std::vector<std::string> scene_facts;    // relations and states it reported then (may be empty)
  std::vector<Attempt> attempts;
  std::vector<Diagnosis> diagnoses;        // accepted ones only
  std::vector<std::string> notes;          // e.g. why the verifier rejected a plan
  // The attempts, diagnoses and notes as text for a prompt ("none yet" when empty).
  std::string HistoryText() const;
  // The attempts at `subtask`, in order.
  std::vector<Attempt> AttemptsAt(const std::string& subtask) const;
  // The motion report of the last attempt at `subtask`, or a sentence saying there was none;
  // when motions of other subtasks (the steps it was replanned into) ran after it, the latest
  // of those too.
  std::string LastReport(const std::string& subtask) const;
  // seen_objects as one line, each name that matches no catalogue object marked as such
  // (it may be the robot itself or a mistake); "(not listed)" when empty.
  std::string SeenText() const;
};

// A verifier's answer.
struct Verdict {
  bool accept = true;
  std::string reason;
  // CheckDiagnosis only: accepted as what was seen, but naming no single cause.
  bool inconclusive = false;
};

// Splits a task into subtasks and asks targeted questions when one fails.
class HighLevelPlanner {
 public:
  virtual ~HighLevelPlanner() = default;
  // Ordered subtasks for `task` (the goal, or a failed subtask when replanning: the diagnosis is
  // then in `knowledge`). Empty when the model gave no usable plan.
  virtual std::vector<std::string> Plan(const std::string& task, const Knowledge& knowledge) = 0;
  // Questions for the perceiver about why `subtask` failed. Empty when none could be had.
  virtual std::vector<std::string> WhyFailed(const std::string& subtask,
                                             const Knowledge& knowledge) = 0;
};

// Grounds the planner in what the cameras see.
class Perceiver {
 public:
  virtual ~Perceiver() = default;
  // What the observations handed to this perceiver must hold.
  virtual ObservationRequest Wants() const { return {}; }
  // The objects seen (names as the perceiver writes them).
  virtual std::vector<std::string> ListObjects(const Observation& observation) = 0;
  // Whether the loop lists the objects again at each look of a diagnosis, the new list replacing
  // the old (so a first look's mistake does not stick).
  virtual bool ListsAgainWhenDiagnosing() const { return false; }
  // Relations and articulation states seen, as structured statements (PerceiverAnswer::facts);
  // empty when the perceiver gives none.
  virtual std::vector<std::string> Facts(const Observation&) { return {}; }
  // The consensus answer to `question`; `objects` is the scene's object list.
  virtual PerceiverAnswer Answer(const std::string& question, const Observation& observation,
                                 const std::vector<ObjectEntry>& objects) = 0;
};

// What the translator is given for one subtask.
struct TranslatorInput {
  std::string subtask;
  std::string goal;                       // the top-level goal, for context
  std::vector<ObjectEntry> objects;       // the scene's valid names
  std::string previous_program;           // the rejected program when repairing, else empty
  std::string previous_error;             // the parser's or verifier's error text, else empty
  // Every name a program may use (points, articulations, objects); a translator that writes
  // names in its own words grounds them to these (empty: no grounding, as for l2r).
  std::vector<std::string> valid_names;
  std::vector<Attempt> tried;  // earlier attempts at this same subtask, with their programs
  std::string history;         // Knowledge::HistoryText() when the subtask was reached
};

// Turns a subtask into a reward program (docs/reward-api.md).
class Translator {
 public:
  virtual ~Translator() = default;
  // The program text; empty when the model gave no usable answer.
  virtual std::string Program(const TranslatorInput& input) = 0;
};

// Screens the other roles' outputs.
class Verifier {
 public:
  virtual ~Verifier() = default;
  // What the observation handed to ConfirmGoal must hold.
  virtual ObservationRequest Wants() const { return {}; }
  // Is `subtasks` a relevant, feasible plan for `task`?
  virtual Verdict CheckPlan(const std::string& task, const std::vector<std::string>& subtasks,
                            const Knowledge& knowledge) = 0;
  // Does `program` implement `subtask`? `knowledge` holds the valid names and the attempts so
  // far (a program that already failed for the subtask is one to question).
  virtual Verdict CheckProgram(const std::string& subtask, const std::string& program,
                               const Knowledge& knowledge) = 0;
  // Is `diagnosis` consistent with the scene's objects and its motion report? Rejects names the
  // scene does not have; Verdict::inconclusive when it is consistent but names no single cause.
  virtual Verdict CheckDiagnosis(const Diagnosis& diagnosis,
                                 const std::vector<ObjectEntry>& objects) = 0;
  // Does `observation` show `goal` achieved (the plan has ended)?
  virtual Verdict ConfirmGoal(const std::string& goal, const Observation& observation) = 0;
  // Whether this verifier is asked, after each subtask of the goal's plan but the last, whether
  // the goal already holds (so the rest of the plan can be skipped).
  virtual bool ConfirmsGoalEarly() const { return false; }
  // Does `observation` already show `goal` achieved before the plan ended? Accepts only what it
  // can see; anything it cannot judge keeps the plan going.
  virtual Verdict ConfirmGoalEarly(const std::string&, const Observation&) {
    return {false, "this verifier does not check the goal before the plan ends"};
  }
};

// Names in `mentioned` that are not catalogue objects, parts, "<colour> <category>" or
// categories of the scene (after lower-casing, dropping articles and joining words with '_').
// Deterministic; the verifier calls it before asking its model.
std::vector<std::string> UnknownObjects(const std::vector<std::string>& mentioned,
                                        const std::vector<ObjectEntry>& objects);

}  // namespace replan
