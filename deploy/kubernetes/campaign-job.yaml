# A campaign as a Kubernetes Indexed Job: one shard per completion index
# (JOB_COMPLETION_INDEX, which `--shard N` reads), all pods writing into one shared volume.
#
#   kubectl create configmap ftc-campaign --from-file=campaign.toml=campaigns/envelope.toml
#   kubectl apply -f deploy/kubernetes/campaign-job.yaml
#   kubectl wait --for=condition=complete job/ftc-campaign --timeout=2h
#   kubectl apply -f deploy/kubernetes/campaign-merge.yaml
#
# `completions` is the shard count and must match the `--shard` argument. A pod that fails is
# retried with the same index and resumes its shard (finished runs are kept on the volume).
apiVersion: batch/v1
kind: Job
metadata:
  name: ftc-campaign
spec:
  completionMode: Indexed
  completions: 16
  parallelism: 16
  backoffLimitPerIndex: 3
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: ftc-hil:latest          # an image with the `ftc` binary on its PATH
          command: ["ftc", "campaign", "/campaign/campaign.toml",
                    "--out", "/results/envelope", "--shard", "16", "--quiet"]
          resources:
            requests: { cpu: "4", memory: 1Gi }
            limits: { cpu: "4", memory: 2Gi }
          volumeMounts:
            - { name: campaign, mountPath: /campaign, readOnly: true }
            - { name: results, mountPath: /results }
      volumes:
        - name: campaign
          configMap: { name: ftc-campaign }
        - name: results
          persistentVolumeClaim: { claimName: ftc-results }   # ReadWriteMany
