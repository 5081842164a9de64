module xbase/ssl-peers

go 1.25.0

tool (
	github.com/RoboCup-SSL/ssl-go-tools/cmd/ssl-log-player
	github.com/RoboCup-SSL/ssl-go-tools/cmd/ssl-log-recorder
	github.com/RoboCup-SSL/ssl-go-tools/cmd/ssl-vision-tracker-client
)

require (
	github.com/RoboCup-SSL/ssl-go-tools v1.12.0 // indirect
	github.com/libp2p/go-reuseport v0.4.0 // indirect
	github.com/pkg/errors v0.9.1 // indirect
	golang.org/x/net v0.55.0 // indirect
	golang.org/x/sys v0.45.0 // indirect
	google.golang.org/protobuf v1.36.11 // indirect
)
