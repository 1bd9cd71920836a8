#!/usr/bin/env python3
"""scikit-learn on the very same feature matrix and folds as bench/har_pfold_benchmark.

Reads $ISENSE_BENCH_INPUTS/har-pfold.csv (label, fold, 30 thesis-mode features), runs one
10-fold P-fold pass per classifier, and prints the run-bench peer JSON:
[{"benchmark": "har-<clf>-pfold", "peer": ..., "peer_seconds": ..., "peer_accuracy": ...}].
The pairs: QuadraticDiscriminantAnalysis ≈ BDM, DecisionTreeClassifier(entropy) ≈ RBA,
NearestCentroid ≈ LSM, KNeighborsClassifier(7) ≈ k-NN, SVC(rbf, gamma=4) ≈ SVM one-vs-one,
OneVsRestClassifier(SVC) ≈ SVM one-vs-rest, MLPClassifier ≈ ANN (a different training
algorithm: not the same method). One thread, as ours.
"""
import json
import os
import statistics
import sys
import time

import numpy as np
import sklearn
from sklearn.discriminant_analysis import QuadraticDiscriminantAnalysis
from sklearn.multiclass import OneVsRestClassifier
from sklearn.neighbors import KNeighborsClassifier, NearestCentroid
from sklearn.neural_network import MLPClassifier
from sklearn.svm import SVC
from sklearn.tree import DecisionTreeClassifier


def load(path):
    data = np.loadtxt(path, delimiter=",", comments="#", skiprows=2)
    return data[:, 2:], data[:, 0].astype(int), data[:, 1].astype(int)


def pfold(make, x, y, fold):
    correct = 0
    for f in range(fold.max() + 1):
        test = fold == f
        model = make().fit(x[~test], y[~test])
        correct += int((model.predict(x[test]) == y[test]).sum())
    return 100.0 * correct / len(y)


def main():
    inputs = os.environ.get("ISENSE_BENCH_INPUTS", "bench-inputs")
    reps = int(os.environ.get("ISENSE_BENCH_REPETITIONS", "5"))
    x, y, fold = load(os.path.join(inputs, "har-pfold.csv"))
    peers = [
        ("har-bdm-pfold", "QuadraticDiscriminantAnalysis", lambda: QuadraticDiscriminantAnalysis(), reps),
        ("har-rba-pfold", "DecisionTreeClassifier(entropy)",
         lambda: DecisionTreeClassifier(criterion="entropy", random_state=0), 1),
        ("har-lsm-pfold", "NearestCentroid", lambda: NearestCentroid(), reps),
        ("har-knn-pfold", "KNeighborsClassifier(7)", lambda: KNeighborsClassifier(7), reps),
        ("har-svm-ovo-pfold", "SVC(rbf, gamma=4)", lambda: SVC(kernel="rbf", gamma=4.0), 1),
        ("har-svm-pfold", "OneVsRestClassifier(SVC(rbf, gamma=4))",
         lambda: OneVsRestClassifier(SVC(kernel="rbf", gamma=4.0)), 1),
        ("har-ann-pfold", "MLPClassifier(12, sgd)",
         lambda: MLPClassifier(hidden_layer_sizes=(12,), activation="logistic", solver="sgd",
                               learning_rate_init=0.2, max_iter=400, random_state=0), 1),
    ]
    out = []
    for name, label, make, n in peers:
        times, acc = [], None
        for _ in range(max(1, n)):
            t0 = time.perf_counter()
            acc = pfold(make, x, y, fold)
            times.append(time.perf_counter() - t0)
        out.append({"benchmark": name, "peer": f"scikit-learn {sklearn.__version__} {label}",
                    "peer_seconds": statistics.median(times), "peer_accuracy": acc})
        print(f"har_sklearn: {name} {label}: {acc:.2f} % in {statistics.median(times):.3f} s", file=sys.stderr)
    json.dump(out, sys.stdout, indent=1)


if __name__ == "__main__":
    import warnings
    warnings.filterwarnings("ignore")
    main()
