;; U-TAMP domain, compact encoding (Agostini & Piater, "Unified Task and Motion Planning
;; using Object-centric Abstractions of Motion Constraints"). Written for utamp.
;;
;; It is the paper's literal reading (tests/data/reference/reference-domain.pddl) with three
;; static tables that bind what the literal reading leaves free, so that grounding stays
;; small while the same plans are admitted:
;;   (allowed-placement ?part1 ?part2)  the task's whitelist of placements (beside isgrasp)
;;   (isopposite ?force ?part1)          Pick: the side an object supports with is opposite
;;                                       the side it rests on (force propagation), so
;;                                       ?o1-force is a function of ?o1-o2, not a free choice
;;   (grasp-free ?p ?f1 ?f2 ?b1 ?b2 ?b3) the three sides a grasp leaves free, one fact per
;;                                       grasp instead of 3! orderings checked by isequal
;; and facts perception computes from geometry:
;;   (can-support ?o2 ?o1) o2's top face is at least as large as o1's footprint: Place puts
;;               o1 only there (Towers of Hanoi: a disc only on a larger one)
;; and, for the closed loop (docs/sim.md):
;;   (room ?s)   a space that gives the hand room: Place-space never fills it (an object
;;               pushed into it can still be picked from it)
;;   (askew ?o)  o was pushed partly over a second region and rests on it by footprint:
;;               no clean or cook until a Pick (which clears it) and a Place
;; Every parameter and precondition of the literal actions is kept, so a plan of this domain
;; is, action for action, a plan of the literal one (tests check this with VAL).
;;
;; Modes: utamp.domains.domain_text("support" | "container" | "hybrid") keeps the actions
;; between the ";; === <name>" markers that the mode needs.
(define (domain utamp)
  (:requirements :strips :typing :negative-preconditions)
  (:types part thing)
  (:constants on under left right front back in - part
              hand air - thing)
  (:predicates
    (oc ?p - part ?o1 - thing ?o2 - thing)   ; part ?p of ?o1 interacts with ?o2 (or air)
    (base ?o - thing ?p - part)              ; ?p is the side of ?o nearest the robot base
    (force ?o - thing ?p - part)             ; ?p is a support surface of ?o
    (isgrasp ?p ?f1 ?f2 - part)              ; legal grasp of the task: palm, finger 1, 2
    (isopposite ?a ?b - part)
    (isequal ?a ?b - part)
    (base2base ?o2base ?o2o1 ?o1o2 ?o1base - part)
    (allowed-placement ?o1o2 ?o2o1 - part)
    (grasp-free ?p ?f1 ?f2 ?b1 ?b2 ?b3 - part)
    (resting-on ?o1 ?o2 - thing)             ; goal "o1 on o2": on o2's upward face, any side down
    (can-support ?o2 ?o1 - thing)            ; ?o2's top can hold ?o1's footprint
    (dishwasher ?s - thing) (microwave ?s - thing)
    (room ?s - thing)                        ; a space for the hand only: nothing placed in it
    (askew ?o - thing)                       ; o stands partly over another region (a push)
    (cleaned ?o - thing) (cooked ?o - thing))



  (:action pick-space
    :parameters (?o1 ?o2 - thing ?o1-h-p ?o1-h-f1 ?o1-h-f2 - part
                 ?o2-h-p ?o2-h-f1 ?o2-h-f2 - thing ?o2-base - part
                 ?o1-bb1 ?o1-bb2 ?o1-bb3 - part)
    :precondition (and
      (oc in hand air)                                    ; hand empty
      (oc in ?o2 ?o1) (force ?o2 in)                      ; StablePlace: o1 inside space o2
      (isgrasp ?o1-h-p ?o1-h-f1 ?o1-h-f2)                 ; StableGrasp: legal grasp
      (oc ?o1-h-p ?o2 ?o2-h-p) (oc ?o1-h-f1 ?o2 ?o2-h-f1) (oc ?o1-h-f2 ?o2 ?o2-h-f2)
      (oc in ?o2-h-p air) (oc in ?o2-h-f1 air) (oc in ?o2-h-f2 air)  ; StableGrasp: room
      (base ?o2 ?o2-base) (not (isopposite ?o2-base ?o1-h-p))        ; Kin
      (grasp-free ?o1-h-p ?o1-h-f1 ?o1-h-f2 ?o1-bb1 ?o1-bb2 ?o1-bb3)) ; bb bookkeeping
    :effect (and
      (oc in hand ?o1) (not (oc in hand air))
      (oc ?o1-h-p ?o1 hand) (oc ?o1-h-f1 ?o1 hand) (oc ?o1-h-f2 ?o1 hand)
      (not (oc in ?o2 ?o1)) (oc in ?o2 air)               ; the space is emptied
      (oc ?o1-bb1 ?o1 air) (oc ?o1-bb2 ?o1 air) (oc ?o1-bb3 ?o1 air)))  ; free sides appear

  (:action place-space
    :parameters (?o1 ?o2 - thing ?o1-h-p ?o1-h-f1 ?o1-h-f2 - part
                 ?o2-h-p ?o2-h-f1 ?o2-h-f2 - thing ?o2-base - part
                 ?o1-bb1 ?o1-bb2 ?o1-bb3 - part)
    :precondition (and
      (oc in hand ?o1)
      (oc ?o1-h-p ?o1 hand) (oc ?o1-h-f1 ?o1 hand) (oc ?o1-h-f2 ?o1 hand)
      (oc in ?o2 air) (force ?o2 in)                      ; StablePlace: an empty space
      (not (room ?o2))                                    ; not one the hand needs
      (isgrasp ?o1-h-p ?o1-h-f1 ?o1-h-f2)                 ; StableGrasp: legal grasp
      (oc ?o1-h-p ?o2 ?o2-h-p) (oc ?o1-h-f1 ?o2 ?o2-h-f1) (oc ?o1-h-f2 ?o2 ?o2-h-f2)
      (oc in ?o2-h-p air) (oc in ?o2-h-f1 air) (oc in ?o2-h-f2 air)  ; StableGrasp: room
      (base ?o2 ?o2-base) (not (isopposite ?o2-base ?o1-h-p))        ; Kin
      (grasp-free ?o1-h-p ?o1-h-f1 ?o1-h-f2 ?o1-bb1 ?o1-bb2 ?o1-bb3)) ; bb bookkeeping
    :effect (and
      (oc in hand air) (not (oc in hand ?o1))
      (not (oc ?o1-h-p ?o1 hand)) (not (oc ?o1-h-f1 ?o1 hand)) (not (oc ?o1-h-f2 ?o1 hand))
      (oc in ?o2 ?o1) (not (oc in ?o2 air))               ; o1 is absorbed by o2
      (not (oc ?o1-bb1 ?o1 air)) (not (oc ?o1-bb2 ?o1 air)) (not (oc ?o1-bb3 ?o1 air))))


)
